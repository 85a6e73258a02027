// Tests for H5Writer, H5Appender and the h5_reader helpers.
// Contract checked: round trips, units everywhere, commit-only final file, identical bytes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "io/h5_reader.hpp"
#include "io/h5_writer.hpp"

namespace fs = std::filesystem;
using namespace chute;

namespace {

class H5WriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ =
        fs::temp_directory_path() / ("chute_h5_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

std::string file_bytes(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

void write_sample(const std::string& out) {
  H5Writer w(out);
  w.attr("/", "seed", std::uint64_t{42});
  w.attr("/", "scene", std::string("name = \"x\"\n[run]\nduration = 1.0\n"));
  w.dataset("/state/position", std::vector<double>{0.5, 1.5, 2.5, 3.5, 4.5, 5.5}, {3, 2}, "a");
  w.dataset("/state/id", std::vector<std::int64_t>{-1, 2, 3}, {3}, "1");
  w.group("/run");
  w.attr("/run", "events", std::uint64_t{123456789});
  H5DoubleAppender log(w, "/log/collisions/t", 0, "sqrt(a/g)");
  for (int k = 0; k < 70000; ++k) {
    double t = 0.25 * k;
    log.append(&t);
  }
  log.finish();
  w.commit();
}

}  // namespace

TEST_F(H5WriterTest, DatasetsAndAttributesRoundTrip) {
  const std::string out = path("rt.h5");
  {
    H5Writer w(out);
    w.dataset("/a/b/x", std::vector<double>{1.0, -2.5, 3.25, 1e-300, 7.0, 8.0}, {2, 3}, "a");
    w.dataset("/a/n", std::vector<std::int64_t>{-5, 0, INT64_MAX}, {3}, "count");
    w.dataset("/a/u", std::vector<std::uint64_t>{UINT64_MAX, 1}, {2}, "count");
    w.dataset("/a/i32", std::vector<std::int32_t>{-7, 9}, {2}, "1");
    w.dataset("/empty", std::vector<double>{}, {0, 3}, "a");
    w.group("/observers/density");
    w.attr("/", "chute_version", std::string("0.1.0"));
    w.attr("/", "dimension", std::int64_t{3});
    w.attr("/", "seed", std::uint64_t{UINT64_MAX});
    w.attr("/a", "sim_time", 12.5);
    w.attr("/a", "sim_time", 13.5);
    w.attr("/a/b/x", "box", std::vector<double>{10.0, 20.0, 30.0});
    w.attr("/observers/density", "note", std::string(""));
    w.commit();
  }
  std::vector<hsize_t> dims;
  EXPECT_EQ(read_doubles(out, "/a/b/x", &dims),
            (std::vector<double>{1.0, -2.5, 3.25, 1e-300, 7.0, 8.0}));
  EXPECT_EQ(dims, (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(read_int64s(out, "/a/n"), (std::vector<std::int64_t>{-5, 0, INT64_MAX}));
  EXPECT_EQ(read_uint64s(out, "/a/u"), (std::vector<std::uint64_t>{UINT64_MAX, 1}));
  EXPECT_EQ(read_int64s(out, "/a/i32"), (std::vector<std::int64_t>{-7, 9}));
  EXPECT_TRUE(read_doubles(out, "/empty", &dims).empty());
  EXPECT_EQ(dims, (std::vector<hsize_t>{0, 3}));
  EXPECT_EQ(read_attr_string(out, "/", "chute_version"), "0.1.0");
  EXPECT_EQ(read_attr_int64(out, "/", "dimension"), 3);
  EXPECT_EQ(read_attr_uint64(out, "/", "seed"), UINT64_MAX);
  EXPECT_EQ(read_attr_double(out, "/a", "sim_time"), 13.5);
  EXPECT_EQ(read_attr_doubles(out, "/a/b/x", "box"), (std::vector<double>{10.0, 20.0, 30.0}));
  EXPECT_EQ(read_attr_string(out, "/observers/density", "note"), "");
  EXPECT_TRUE(has_object(out, "/observers/density"));
  EXPECT_FALSE(has_object(out, "/observers/missing/deeper"));
  EXPECT_FALSE(has_attr(out, "/a", "nope"));
  EXPECT_THROW(read_int64s(out, "/a/b/x"), InputError);
  EXPECT_THROW(read_doubles(out, "/a/n"), InputError);
}

TEST_F(H5WriterTest, EveryDatasetHasUnits) {
  const std::string out = path("units.h5");
  write_sample(out);
  EXPECT_EQ(read_attr_string(out, "/state/position", "units"), "a");
  EXPECT_EQ(read_attr_string(out, "/state/id", "units"), "1");
  EXPECT_EQ(read_attr_string(out, "/log/collisions/t", "units"), "sqrt(a/g)");
}

TEST_F(H5WriterTest, FinalFileAppearsOnlyOnCommit) {
  const std::string out = path("final.h5");
  H5Writer w(out);
  w.dataset("/x", std::vector<double>{1.0}, {1}, "1");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(fs::exists(out + ".tmp"));
  w.commit();
  EXPECT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".tmp"));
  EXPECT_THROW(w.dataset("/y", std::vector<double>{1.0}, {1}, "1"), OutputError);
}

TEST_F(H5WriterTest, UncommittedWriterLeavesNothing) {
  const std::string out = path("abandoned.h5");
  {
    H5Writer w(out);
    H5Int64Appender log(w, "/log/i", 0, "1");
    std::int64_t v = 1;
    log.append(&v);
    w.dataset("/x", std::vector<double>{1.0, 2.0}, {2}, "1");
  }
  auto bad_dims = [&] {
    H5Writer w(out);
    w.dataset("/x", std::vector<double>{1.0, 2.0}, {3}, "1");
  };
  EXPECT_THROW(bad_dims(), std::invalid_argument);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".tmp"));
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(H5WriterTest, MissingDirectoryThrowsOutputError) {
  const std::string out = path("no/such/dir/out.h5");
  EXPECT_THROW(H5Writer{out}, OutputError);
  const std::string message = error_of([&] { H5Writer w(out); });
  EXPECT_EQ(message, "cannot create output '" + out + "': directory '" + path("no/such/dir") +
                         "' does not exist");
}

TEST_F(H5WriterTest, ErrorsNameOperationAndPath) {
  H5Writer w(path("err.h5"));
  w.dataset("/x", std::vector<double>{1.0}, {1}, "1");
  std::string msg = error_of([&] { w.dataset("/x", std::vector<double>{1.0}, {1}, "1"); });
  EXPECT_NE(msg.find("cannot create dataset '/x'"), std::string::npos) << msg;
  EXPECT_THROW(w.attr("/missing", "k", 1.0), OutputError);
  EXPECT_THROW(w.group("/x/y"), OutputError);
  {
    H5DoubleAppender open(w, "/log/t", 0, "1");
    EXPECT_THROW(w.commit(), OutputError);
  }
  w.commit();
}

TEST_F(H5WriterTest, SameDataGivesIdenticalBytes) {
  const std::string a = path("a.h5");
  const std::string b = path("b.h5");
  write_sample(a);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  write_sample(b);
  std::string bytes_a = file_bytes(a);
  const std::vector<double> log = H5Reader(a).doubles("/log/collisions/t");  // compressed in a
  ASSERT_EQ(log.size(), 70000u);
  EXPECT_EQ(log.back(), 0.25 * 69999);
  EXPECT_TRUE(bytes_a == file_bytes(b));
}

TEST_F(H5WriterTest, AppenderRoundTripsManyRows) {
  const std::string out = path("log.h5");
  const std::int64_t rows = 200000;
  {
    H5Writer w(out);
    H5DoubleAppender pos(w, "/log/collisions/position", 3, "a");
    H5Int64Appender ids(w, "/log/collisions/i", 0, "1");
    for (std::int64_t k = 0; k < rows; ++k) {
      double row[3] = {0.5 * k, -1.0 * k, 1e-3 * k};
      pos.append(row);
      ids.append(&k);
    }
    EXPECT_EQ(pos.rows(), static_cast<std::uint64_t>(rows));
    pos.finish();
    ids.finish();
    H5DoubleAppender empty(w, "/log/empty", 2, "a");
    empty.finish();
    w.commit();
  }
  std::vector<hsize_t> dims;
  std::vector<double> pos = read_doubles(out, "/log/collisions/position", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{static_cast<hsize_t>(rows), 3}));
  std::vector<std::int64_t> ids = read_int64s(out, "/log/collisions/i", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{static_cast<hsize_t>(rows)}));
  bool ok = pos.size() == 3 * static_cast<std::size_t>(rows) && ids.size() == pos.size() / 3;
  for (std::int64_t k = 0; ok && k < rows; ++k)
    ok = pos[3 * k] == 0.5 * k && pos[3 * k + 1] == -1.0 * k && pos[3 * k + 2] == 1e-3 * k &&
         ids[k] == k;
  EXPECT_TRUE(ok);
  EXPECT_TRUE(read_doubles(out, "/log/empty", &dims).empty());
  EXPECT_EQ(dims, (std::vector<hsize_t>{0, 2}));
}

TEST_F(H5WriterTest, ReaderRejectsMissingForeignAndAbsent) {
  const std::string missing = path("missing.h5");
  const std::string foreign = path("foreign.h5");
  std::ofstream(foreign) << "not hdf5 at all\n";
  const std::string good = path("good.h5");
  write_sample(good);
  std::string msg = error_of([&] { read_doubles(missing, "/x"); });
  EXPECT_NE(msg.find(missing), std::string::npos) << msg;
  EXPECT_THROW(has_object(missing, "/x"), InputError);
  msg = error_of([&] { read_attr_string(foreign, "/", "scene"); });
  EXPECT_NE(msg.find(foreign), std::string::npos) << msg;
  EXPECT_THROW(read_int64s(foreign, "/x"), InputError);
  msg = error_of([&] { read_doubles(good, "/state/nothing"); });
  EXPECT_NE(msg.find("/state/nothing"), std::string::npos) << msg;
  EXPECT_THROW(read_attr_double(good, "/run", "sim_time"), InputError);
  EXPECT_THROW(read_attr_int64(good, "/nowhere", "x"), InputError);
}
