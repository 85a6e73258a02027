// Scratch: a fresh directory for the tests that run the binary. root_ (from mkdtemp under the
// system temp directory) holds what a test keeps outside the binary's sight (captured streams);
// work_ is where the binary runs. Removed with the object.
#pragma once
#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace chute::test {

namespace fs = std::filesystem;

inline std::string quote(const std::string& s) { return "'" + s + "'"; }  // for std::system

inline std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

class Scratch {
 public:
  explicit Scratch(const std::string& prefix) {
    std::string tmpl = (fs::temp_directory_path() / (prefix + "_XXXXXX")).string();
    if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error(std::strerror(errno));
    root_ = tmpl;
    work_ = root_ / "work";
    fs::create_directory(work_);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  std::string path(const std::string& name) const { return (work_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(work_ / name, std::ios::binary) << text;
  }
  std::set<std::string> files() const {  // the names in work_
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(work_)) names.insert(e.path().filename().string());
    return names;
  }

 protected:
  fs::path root_, work_;
};

}  // namespace chute::test
