// Per-grain columns: one double per grain that an effect keeps (the TC model's last collision)
// or the kernel itself (rest_since), declared once and then handled by the kernel alone. It
// keeps each column in storage order, moving it with the grains when they are sorted by cell,
// shifts it at a clock rebase when it holds times on the rebased clock, and puts it in the
// engine's image by name, so that checkpoints store it (io/checkpoint.cpp) and a resumed engine
// finds it again. An effect declares its columns as
//   static constexpr GrainColumn columns[] = {{"name", initial, clock, "units"}};
// and reads or writes column k as e.template column<Effect>(k)[i] (core/loop.hpp).
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace chute {

struct GrainColumn {
  std::string_view name;         // unique in an engine: the image's and the checkpoint's name
  double initial = 0.0;          // every grain's value in an engine built from a State
  bool clock = false;            // a time on the rebased clock: a rebase to t subtracts t
  std::string_view units = "1";  // the checkpoint dataset's units
};

// A column in an engine's image: its declaration and the values in storage order.
struct ImageColumn {
  std::string name;
  double initial = 0.0;
  bool clock = false;
  std::string units = "1";
  std::vector<double> values;
};

}  // namespace chute
