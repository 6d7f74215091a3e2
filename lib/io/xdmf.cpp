#include "io/xdmf.hpp"

#include <sstream>

namespace triax::io {
namespace {

const char* number_type(XdmfAttribute::Type t) {
  switch (t) {
    case XdmfAttribute::Type::float64: return R"(NumberType="Float" Precision="8")";
    case XdmfAttribute::Type::int32: return R"(NumberType="Int" Precision="4")";
    case XdmfAttribute::Type::uint8: return R"(NumberType="UChar" Precision="1")";
  }
  return "";
}

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::string xdmf_point_clouds(const std::string& h5_file, const std::vector<XdmfGrid>& grids) {
  std::ostringstream x;
  const std::string file = xml_escaped(h5_file);
  x << "<?xml version=\"1.0\" ?>\n"
    << "<Xdmf Version=\"2.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"states\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
  for (const XdmfGrid& g : grids) {
    const std::string group = xml_escaped(g.group);
    x << "      <Grid Name=\"" << xml_escaped(g.name) << "\" GridType=\"Uniform\">\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << g.points << "\"/>\n"
      << "        <Geometry GeometryType=\"XYZ\">\n"
      << "          <DataItem Dimensions=\"" << g.points << " 3\" Format=\"HDF\" " << number_type(XdmfAttribute::Type::float64)
      << ">" << file << ":" << group << "/particles/position</DataItem>\n"
      << "        </Geometry>\n";
    for (const XdmfAttribute& a : g.attributes) {
      x << "        <Attribute Name=\"" << xml_escaped(a.name) << "\" AttributeType=\""
        << (a.components == 3 ? "Vector" : "Scalar") << "\" Center=\"Node\">\n"
        << "          <DataItem Dimensions=\"" << g.points << (a.components == 3 ? " 3" : "")
        << "\" Format=\"HDF\" " << number_type(a.type) << ">" << file << ":" << group << "/"
        << xml_escaped(a.dataset) << "</DataItem>\n"
        << "        </Attribute>\n";
    }
    x << "      </Grid>\n";
  }
  x << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  return x.str();
}

}  // namespace triax::io
