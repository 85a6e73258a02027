// libFuzzer harness for the scene parser and validator: any input must either parse or raise
// InputError (exit status 2 in the CLI); a crash, hang or sanitizer report is a bug.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "io/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/chute_fuzz_" + std::to_string(getpid()) + ".toml";
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  try {
    const chute::Scene s = chute::parse_scene(path);
    chute::parse_scene(path, {"run.seed=7"});
  } catch (const chute::InputError&) {
  }
  return 0;
}
