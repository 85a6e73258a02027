// Snapshots observer: only times in (t0, t0 + T] are sampled; the HDF5 datasets read back exactly
// (with units and t); the XDMF sidecar names every dataset, its shape and the final file name.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/h5_reader.hpp"
#include "io/h5_writer.hpp"
#include "observers/snapshots.hpp"

namespace fs = std::filesystem;
using namespace chute;

namespace {

fs::path fresh_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir =
      fs::temp_directory_path() / ("chute_snap_" + std::to_string(::getpid()) + "_" + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Three grains whose coordinates encode (time, grain, axis), so every value is distinct.
template <int D>
State<D> state_at(double t) {
  State<D> s;
  for (int i = 0; i < 3; ++i) {
    Vec<D> r, v;
    for (int a = 0; a < D; ++a) {
      r[a] = t + 0.1 * i + 0.01 * a + 1.0 / 3.0;
      v[a] = -t + 0.5 * i - 0.25 * a;
    }
    s.r.push_back(r);
    s.v.push_back(v);
    s.radius.push_back(1.0 + 0.1 * i);
    s.mass.push_back(1.0);
  }
  return s;
}

template <int D>
void snapshots_round_trip() {
  const fs::path dir = fresh_dir();
  Window<D> window;
  window.t0 = 1.0;
  window.T = 10.0;
  window.n = 3;
  Snapshots<D> snaps(SnapshotsSpec{{0.5, 1.0, 2.0, 5.5, 11.0, 12.0}}, window);
  EXPECT_EQ(snaps.name(), "snapshots");
  EXPECT_EQ(snaps.sample_times(), (std::vector<double>{2.0, 5.5, 11.0}));

  const std::vector<double> at{2.0, 5.5};
  for (double t : at) snaps.sample(t, state_at<D>(t));
  const std::string h5 = (dir / "run.h5").string();
  {
    H5Writer w(h5);
    snaps.write(w, "/observers/snapshots");
    w.commit();
  }
  EXPECT_EQ(read_doubles(h5, "/observers/snapshots/times"), at);
  EXPECT_EQ(read_attr_string(h5, "/observers/snapshots/times", "units"), "sqrt(a/g)");
  for (std::size_t k = 0; k < at.size(); ++k) {
    const State<D> s = state_at<D>(at[k]);
    const std::string g = "/observers/snapshots/" + std::to_string(k);
    std::vector<hsize_t> dims;
    const auto r = read_doubles(h5, g + "/position", &dims);
    EXPECT_EQ(dims, (std::vector<hsize_t>{3, D}));
    const auto v = read_doubles(h5, g + "/velocity", &dims);
    EXPECT_EQ(dims, (std::vector<hsize_t>{3, D}));
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < D; ++a) {
        EXPECT_EQ(r[i * D + a], s.r[i][a]);
        EXPECT_EQ(v[i * D + a], s.v[i][a]);
      }
    if (D == 2) {  // the sidecar's three-component velocity
      const auto xyz = read_doubles(h5, g + "/velocity_xyz", &dims);
      EXPECT_EQ(dims, (std::vector<hsize_t>{3, 3}));
      for (int i = 0; i < 3; ++i)
        EXPECT_EQ((std::vector<double>(xyz.begin() + 3 * i, xyz.begin() + 3 * i + 3)),
                  (std::vector<double>{s.v[i][0], s.v[i][1], 0.0}));
    }
    EXPECT_EQ(read_doubles(h5, g + "/radius"), s.radius);
    EXPECT_EQ(read_attr_double(h5, g, "t"), at[k]);
    EXPECT_EQ(read_attr_string(h5, g + "/position", "units"), "a");
    EXPECT_EQ(read_attr_string(h5, g + "/velocity", "units"), "sqrt(g a)");
    EXPECT_EQ(read_attr_string(h5, g + "/radius", "units"), "a");
  }
  EXPECT_FALSE(has_object(h5, "/observers/snapshots/2"));

  const fs::path xmf = dir / "run.h5.xmf";
  snaps.write_xdmf(h5, xmf.string());
  EXPECT_FALSE(fs::exists(xmf.string() + ".tmp"));
  const std::string x = text_of(xmf);
  SCOPED_TRACE(x);
  const std::string nd = "Dimensions=\"3 " + std::to_string(D) + "\"";
  for (const char* name : {"position", D == 3 ? "velocity" : "velocity_xyz", "radius"})
    for (std::size_t k = 0; k < at.size(); ++k)
      EXPECT_EQ(occurrences(x, ">run.h5:/observers/snapshots/" + std::to_string(k) + "/" + name +
                                   "</DataItem>"),
                1u)
          << name << " " << k;
  EXPECT_EQ(occurrences(x, "TopologyType=\"Polyvertex\" NumberOfElements=\"3\""), 2u);
  EXPECT_EQ(occurrences(x, nd), D == 3 ? 4u : 2u);  // positions (and 3D velocities)
  EXPECT_EQ(occurrences(x, "Dimensions=\"3 3\""), D == 3 ? 4u : 2u);  // velocities
  EXPECT_EQ(occurrences(x, "Dimensions=\"3\""), 2u);
  EXPECT_EQ(occurrences(x, "Dimensions=\"3 1\" NumberType=\"Int\""), 2u);  // connectivity
  EXPECT_EQ(occurrences(x, ">run.h5:/observers/snapshots/nodes</DataItem>"), 2u);
  EXPECT_EQ(occurrences(x, D == 3 ? "GeometryType=\"XYZ\"" : "GeometryType=\"XY\""), 2u);
  EXPECT_EQ(occurrences(x, "CollectionType=\"Temporal\""), 1u);
  EXPECT_EQ(occurrences(x, "<Time Value=\"2\"/>"), 1u);
  EXPECT_EQ(occurrences(x, "<Time Value=\"5.5\"/>"), 1u);
  EXPECT_EQ(occurrences(x, ".tmp"), 0u);
  EXPECT_EQ(occurrences(x, dir.string()), 0u);
  fs::remove_all(dir);
}

}  // namespace

TEST(Snapshots, RoundTripAndXdmf2D) { snapshots_round_trip<2>(); }
TEST(Snapshots, RoundTripAndXdmf3D) { snapshots_round_trip<3>(); }

TEST(Snapshots, XdmfRefersToTheHdf5FileRelativeToItsFolder) {
  const fs::path dir = fresh_dir();
  fs::create_directories(dir / "side");
  Window<3> window;
  window.T = 1.0;
  Snapshots<3> snaps(SnapshotsSpec{{0.5}}, window);
  snaps.sample(0.5, state_at<3>(0.5));
  snaps.write_xdmf((dir / "out" / ".." / "a&b.h5").string(), (dir / "side" / "v.xmf").string());
  const std::string x = text_of(dir / "side" / "v.xmf");
  EXPECT_NE(x.find(">../a&amp;b.h5:/observers/snapshots/0/position<"), std::string::npos) << x;
  fs::remove_all(dir);
}

TEST(Snapshots, NoSampleWritesEmptyTimes) {
  const fs::path dir = fresh_dir();
  Window<2> window;
  window.t0 = 3.0;
  window.T = 1.0;
  Snapshots<2> snaps(SnapshotsSpec{{1.0, 3.0}}, window);
  EXPECT_TRUE(snaps.sample_times().empty());
  const std::string h5 = (dir / "empty.h5").string();
  {
    H5Writer w(h5);
    snaps.write(w, "/observers/snapshots");
    w.commit();
  }
  EXPECT_TRUE(read_doubles(h5, "/observers/snapshots/times").empty());
  fs::remove_all(dir);
}
