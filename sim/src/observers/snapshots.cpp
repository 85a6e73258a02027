// Snapshot output: HDF5 datasets under /observers/snapshots and the XDMF text pointing into them.
// Contract: one group per snapshot k = 0, 1, ...; the XDMF names every dataset with its shape,
// vectors with three components (2D velocities through velocity_xyz).
#include "observers/snapshots.hpp"

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace chute {

namespace {

std::string shortest(double x) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// An HDF5 DataItem of 8-byte `type` ("Float", "Int"): `dims` as "N" or "N D", `ref` as
// "file.h5:/path".
void data_item(std::ostream& out, const std::string& dims, const char* type,
               const std::string& ref) {
  out << "          <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type
      << "\" Precision=\"8\" Format=\"HDF\">" << ref << "</DataItem>\n";
}

}  // namespace

void write_snapshots(H5Writer& w, const std::string& group, const std::vector<Snapshot>& taken,
                     int D) {
  std::vector<double> times;
  for (std::size_t k = 0; k < taken.size(); ++k) {
    const Snapshot& s = taken[k];
    const hsize_t n = s.radius.size();
    const std::string g = group + "/" + std::to_string(k);
    w.dataset(g + "/position", s.position, {n, static_cast<hsize_t>(D)}, "a");
    w.dataset(g + "/velocity", s.velocity, {n, static_cast<hsize_t>(D)}, "sqrt(g a)");
    if (D == 2) {  // XDMF readers take vectors of three components
      std::vector<double> xyz(3 * n, 0.0);
      for (std::size_t i = 0; i < n; ++i)
        for (int a = 0; a < 2; ++a) xyz[3 * i + a] = s.velocity[2 * i + a];
      w.dataset(g + "/velocity_xyz", xyz, {n, 3}, "sqrt(g a)");
      w.attr(g + "/velocity_xyz", "meaning",
             "velocity with a zero z component, for the XDMF sidecar");
    }
    w.dataset(g + "/radius", s.radius, {n}, "a");
    w.attr(g, "t", s.t);
    times.push_back(s.t);
  }
  if (!taken.empty()) {
    std::vector<std::int64_t> nodes(taken.front().radius.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) nodes[i] = static_cast<std::int64_t>(i);
    w.dataset(group + "/nodes", nodes, {nodes.size(), 1}, "1");
    w.attr(group + "/nodes", "meaning",
           "grain indices, the Polyvertex connectivity of the XDMF sidecar");
  }
  w.dataset(group + "/times", times, {static_cast<hsize_t>(times.size())}, "sqrt(a/g)");
}

std::vector<Snapshot> read_snapshots(const H5Reader& r, const std::string& group, int D) {
  std::vector<Snapshot> taken;
  for (double t : r.doubles(group + "/times")) {
    const std::string g = group + "/" + std::to_string(taken.size());
    Snapshot s{t, r.doubles(g + "/position"), r.doubles(g + "/velocity"), r.doubles(g + "/radius")};
    const std::size_t n = s.radius.size() * static_cast<std::size_t>(D);
    if (s.position.size() != n || s.velocity.size() != n || r.attr_double(g, "t") != t)
      throw InputError(r.file() + ": snapshot '" + g + "' is inconsistent");
    taken.push_back(std::move(s));
  }
  return taken;
}

std::string snapshots_xdmf(const std::string& h5_ref, const std::string& group,
                           const std::vector<Snapshot>& taken, int D) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf Version=\"3.0\">\n  <Domain>\n"
      << "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  const std::string file = xml_escaped(h5_ref) + ":" + group + "/";
  for (std::size_t k = 0; k < taken.size(); ++k) {
    const std::string n = std::to_string(taken[k].radius.size());
    const std::string at = file + std::to_string(k) + "/";
    out << "      <Grid Name=\"snapshot_" << k << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << shortest(taken[k].t) << "\"/>\n"
        << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
        << "\" NodesPerElement=\"1\">\n";
    data_item(out, n + " 1", "Int", file + "nodes");
    out << "        </Topology>\n"
        << "        <Geometry GeometryType=\"" << (D == 3 ? "XYZ" : "XY") << "\">\n";
    data_item(out, n + " " + std::to_string(D), "Float", at + "position");
    out << "        </Geometry>\n"
        << "        <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    data_item(out, n, "Float", at + "radius");
    out << "        </Attribute>\n"
        << "        <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n";
    data_item(out, n + " 3", "Float", at + (D == 3 ? "velocity" : "velocity_xyz"));
    out << "        </Attribute>\n      </Grid>\n";
  }
  out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return out.str();
}

void write_snapshots_xdmf(const std::string& h5_path, const std::string& xmf_path,
                          const std::string& group, const std::vector<Snapshot>& taken, int D) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::absolute(xmf_path).lexically_normal().parent_path();
  const std::string ref =
      fs::absolute(h5_path).lexically_normal().lexically_relative(folder).generic_string();
  const std::string tmp = xmf_path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << snapshots_xdmf(ref, group, taken, D);
    out.close();
    if (!out) throw OutputError("cannot write XDMF file '" + tmp + "'");
  }
  std::error_code ec;
  fs::rename(tmp, xmf_path, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    throw OutputError("cannot rename '" + tmp + "' to '" + xmf_path + "': " + why);
  }
}

}  // namespace chute
