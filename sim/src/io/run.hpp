// The run driver lives in app/run.hpp; this include stands until sim/bench/bench.cpp names it.
#pragma once
#include "app/run.hpp"
