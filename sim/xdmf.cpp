#include "xdmf.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "trajectory_layout.h"

namespace drumseg::sim {
namespace {

// A file name as XML attribute and element text: '&', '<', '>' and quotes
// would end the text or the attribute.
std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

void write_xdmf(const std::string& xdmf_path, const std::string& h5_path, int n,
                const std::vector<double>& frame_times) {
  const std::string h5 = xml_escaped(std::filesystem::path(h5_path).filename().string());
  const long frames = static_cast<long>(frame_times.size());
  // Written beside and renamed over: a kill never leaves half a sidecar.
  const std::string partial = xdmf_path + ".partial";
  std::ofstream out(partial);
  if (!out) throw std::runtime_error("cannot write " + xdmf_path);
  // Frame times round-trip: they sit on the nearest step, not on round values.
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n<Domain>\n"
      << "<Grid Name=\"grains\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  auto slab = [&](const char* dataset, long frame, int width) {
    std::ostringstream s;
    s << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << n << " " << width << "\" Type=\"HyperSlab\">\n"
      << "  <DataItem Dimensions=\"3 3\" Format=\"XML\">" << frame << " 0 0  1 1 1  1 " << n << " " << width
      << "</DataItem>\n"
      << "  <DataItem Dimensions=\"" << frames << " " << n << " " << width
      << "\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" << h5 << ":" << dataset << "</DataItem>\n"
      << "</DataItem>\n";
    return s.str();
  };
  const std::string pos = std::string(layout::kPosition) + "/" + layout::kValue;
  const std::string vel = std::string(layout::kVelocity) + "/" + layout::kValue;
  for (long k = 0; k < frames; ++k) {
    out << "<Grid Name=\"frame" << k << "\" GridType=\"Uniform\">\n"
        << "<Time Value=\"" << frame_times[k] << "\"/>\n"
        << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
        << "<Geometry GeometryType=\"XYZ\">\n" << slab(pos.c_str(), k, 3) << "</Geometry>\n"
        << "<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n" << slab(vel.c_str(), k, 3)
        << "</Attribute>\n"
        << "<Attribute Name=\"species\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << "<DataItem Dimensions=\"" << n << "\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">" << h5 << ":"
        << layout::kSpecies << "</DataItem>\n</Attribute>\n"
        << "<Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n"
        << "<DataItem Dimensions=\"" << n << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":"
        << layout::kRadius << "</DataItem>\n</Attribute>\n"
        << "</Grid>\n";
  }
  out << "</Grid>\n</Domain>\n</Xdmf>\n";
  out.close();
  if (!out) throw std::runtime_error("cannot write " + xdmf_path);
  std::filesystem::rename(partial, xdmf_path);
}

}  // namespace drumseg::sim
