// The data format of the output (docs/output.md): the root attribute `format`, compression of
// large datasets, dimension scales on histogram and profile axes, `meaning` on the
// collision-time datasets. H5Writer directly, then the real binary on a small 2D chute.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "io/h5_reader.hpp"
#include "io/h5_writer.hpp"
#include "scratch.hpp"

using namespace chute;

namespace {

// The filters of a dataset, in pipeline order (empty: none); contiguous tells the layout.
struct Storage {
  std::vector<H5Z_filter_t> filters;
  bool contiguous = false;
};

Storage storage_of(const std::string& file, const std::string& path) {
  Storage s;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  const hid_t p = H5Dget_create_plist(d);
  s.contiguous = H5Pget_layout(p) == H5D_CONTIGUOUS;
  for (int k = 0; k < H5Pget_nfilters(p); ++k) {
    unsigned flags = 0;
    std::size_t n = 0;
    s.filters.push_back(H5Pget_filter2(p, k, &flags, &n, nullptr, 0, nullptr, nullptr));
  }
  H5Pclose(p);
  H5Dclose(d);
  H5Fclose(f);
  return s;
}

// Whether `scale` is a dimension scale attached to axis `axis` of `path`.
bool attached(const std::string& file, const std::string& path, const std::string& scale,
              unsigned axis) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  const hid_t s = H5Dopen2(f, scale.c_str(), H5P_DEFAULT);
  const bool yes = d >= 0 && s >= 0 && H5DSis_scale(s) > 0 && H5DSis_attached(d, s, axis) > 0;
  H5Dclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return yes;
}

const std::vector<H5Z_filter_t> kShuffleDeflate = {H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE};

TEST(DataFormat, LargeDatasetsAreCompressedSmallOnesContiguous) {
  test::Scratch dir("chute_format");
  const std::string out = dir.path("w.h5");
  const std::size_t big = H5Writer::kFilterBytes / 8;  // doubles: exactly the threshold
  std::vector<double> x(big);
  for (std::size_t k = 0; k < big; ++k) x[k] = 0.25 * static_cast<double>(k % 7);
  {
    H5Writer w(out);
    w.dataset("/big", x, {big / 4, 4}, "a");
    w.dataset("/small", std::vector<double>(x.begin(), x.end() - 1), {big - 1}, "a");
    H5Int64Appender log(w, "/log", 0, "1");
    const std::int64_t row = 3;
    log.append(&row);
    log.finish();
    w.commit();
  }
  EXPECT_EQ(storage_of(out, "/big").filters, kShuffleDeflate);
  EXPECT_FALSE(storage_of(out, "/big").contiguous);
  EXPECT_TRUE(storage_of(out, "/small").filters.empty());
  EXPECT_TRUE(storage_of(out, "/small").contiguous);
  EXPECT_EQ(storage_of(out, "/log").filters, kShuffleDeflate);
  const H5Reader r(out);
  EXPECT_EQ(r.doubles("/big"), x);
  EXPECT_EQ(r.int64s("/log"), (std::vector<std::int64_t>{3}));
}

TEST(DataFormat, ScalesAttachToTheirAxes) {
  test::Scratch dir("chute_format");
  const std::string out = dir.path("s.h5");
  {
    H5Writer w(out);
    w.dataset("/g/x", std::vector<double>{0.5, 1.5, 2.5}, {3}, "a");
    w.dataset("/g/b", std::vector<double>{1.0, 2.0}, {2}, "sqrt(a/g)");
    w.dataset("/g/h/counts", std::vector<std::int64_t>(6, 1), {2, 3}, "count");
    w.scale("/g/x");
    w.scale("/g/b");
    w.attach_scales("/g/h/counts", {"/g/b", "/g/x"});
    w.dataset("/g/h/row", std::vector<std::int64_t>(3, 0), {3}, "count");
    w.attach_scales("/g/h/row", {""});
    EXPECT_THROW(w.attach_scales("/g/h/row", {"/g/absent"}), OutputError);
    w.commit();
  }
  EXPECT_TRUE(attached(out, "/g/h/counts", "/g/b", 0));
  EXPECT_TRUE(attached(out, "/g/h/counts", "/g/x", 1));
  EXPECT_FALSE(attached(out, "/g/h/counts", "/g/x", 0));
  EXPECT_FALSE(attached(out, "/g/h/row", "/g/x", 0));
  const H5Reader r(out);
  EXPECT_EQ(r.attr_string("/g/x", "NAME"), "x");
  EXPECT_EQ(r.attr_string("/g/x", "CLASS"), "DIMENSION_SCALE");
}

// A 2D chute of 120 disks with every observer, run by the binary for 10 + 10 time units.
const char* kScene = R"(dimension = 2
[box]
size = [12.0, 40.0]
[grains]
count = 120
radius = 1.0
polydispersity = 0.15
[gravity]
g = 1.0
[walls.x]
type = "lossy"
loss = 0.1
[walls.bottom]
type = "sieve"
p = 0.5
entry_depth = 15.0
[walls.top]
type = "reflecting"
[run]
warmup = 10.0
duration = 10.0
seed = 3
[observe.profiles]
dy = 2.0
every = 0.5
[observe.width]
heights = [5.0, 20.0]
dx = 1.0
every = 0.5
[observe.collision_times]
cutoffs = [0.5]
blocks = 2
[[observe.collision_times.region]]
name = "low"
x = [0.0, 12.0]
y = [0.0, 10.0]
[observe.snapshots]
times = [15.0, 20.0]
)";

class DataFormatRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::Scratch("chute_format_run");
    dir_->write("scene.toml", kScene);
    const std::string cmd = test::quote(CHUTE_BINARY) + " run " +
                            test::quote(dir_->path("scene.toml")) + " -o " +
                            test::quote(dir_->path("run.h5")) + " --quiet";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::string file() { return dir_->path("run.h5"); }
  static test::Scratch* dir_;
};
test::Scratch* DataFormatRun::dir_ = nullptr;

const std::string kCT = "/observers/collision_times";

TEST_F(DataFormatRun, RootAttributeFormatIsTheLayoutVersion) {
  const H5Reader r(file());
  EXPECT_EQ(r.attr_int64("/", "format"), 4);
}

TEST_F(DataFormatRun, HistogramAxesHaveTheirScales) {
  const std::string g = kCT + "/low/";
  EXPECT_TRUE(attached(file(), g + "tau_log_counts", kCT + "/block_centres", 0));
  EXPECT_TRUE(attached(file(), g + "tau_log_counts", kCT + "/tau_log_centres", 1));
  EXPECT_TRUE(attached(file(), g + "tau_log_overflow", kCT + "/block_centres", 0));
  EXPECT_TRUE(attached(file(), g + "distance_counts", kCT + "/distance_centres", 1));
  EXPECT_TRUE(attached(file(), g + "tau_lin_counts", kCT + "/tau_lin_centres", 1));
  EXPECT_TRUE(attached(file(), g + "impulse_counts", kCT + "/impulse_centres", 1));
  EXPECT_TRUE(attached(file(), g + "tau_impulse_counts", kCT + "/tau_log_centres", 1));
  EXPECT_TRUE(attached(file(), g + "tau_impulse_counts", kCT + "/impulse_centres", 2));
  EXPECT_TRUE(attached(file(), g + "cutoff_tau_counts", kCT + "/cutoffs", 0));
  EXPECT_TRUE(attached(file(), g + "cutoff_tau_counts", kCT + "/block_centres", 1));
  EXPECT_TRUE(attached(file(), g + "wall_cutoff_tau_underflow", kCT + "/cutoffs", 0));
  EXPECT_TRUE(attached(file(), "/observers/profiles/phi", "/observers/profiles/y", 0));
  EXPECT_TRUE(attached(file(), "/observers/profiles/pressure", "/observers/profiles/y", 0));
  EXPECT_TRUE(attached(file(), "/observers/width/vy", "/observers/width/heights", 0));
  EXPECT_TRUE(attached(file(), "/observers/width/samples", "/observers/width/x", 1));
}

TEST_F(DataFormatRun, BinCentresLieBetweenTheirEdges) {
  const H5Reader r(file());
  for (const char* axis : {"tau_log", "distance", "tau_lin", "impulse", "block"}) {
    SCOPED_TRACE(axis);
    const std::vector<double> e = r.doubles(kCT + "/" + axis + "_edges"),
                              c = r.doubles(kCT + "/" + axis + "_centres");
    ASSERT_EQ(c.size() + 1, e.size());
    for (std::size_t k = 0; k < c.size(); ++k) {
      EXPECT_GT(c[k], e[k]);
      EXPECT_LT(c[k], e[k + 1]);
    }
    EXPECT_EQ(r.attr_string(kCT + "/" + axis + "_centres", "units"),
              r.attr_string(kCT + "/" + axis + "_edges", "units"));
  }
}

TEST_F(DataFormatRun, CollisionTimeDatasetsCarryMeaning) {
  const H5Reader r(file());
  for (const char* name :
       {"tau_log_counts", "tau_log_underflow", "tau_log_overflow", "tau_lin_counts",
        "tau_lin_overflow", "distance_counts", "tau_impulse_counts", "tau_impulse_outside",
        "impulse_counts", "wall_impulse_overflow", "wall_tau_counts", "cutoff_tau_counts",
        "wall_cutoff_tau_counts"}) {
    SCOPED_TRACE(name);
    EXPECT_FALSE(r.attr_string(kCT + "/low/" + name, "meaning").empty());
  }
  for (const char* name : {"tau_log_edges", "cutoffs", "block_centres"})
    EXPECT_FALSE(r.attr_string(kCT + "/" + name, "meaning").empty()) << name;
}

TEST_F(DataFormatRun, LargeHistogramsAreCompressed) {
  // 20 per decade from 1e-8 to 1e4 by 200 |J| bins, two blocks: 240 x 200 x 2 counts
  EXPECT_EQ(storage_of(file(), kCT + "/low/tau_impulse_counts").filters, kShuffleDeflate);
  EXPECT_TRUE(storage_of(file(), "/state/radius").contiguous);
}

}  // namespace
