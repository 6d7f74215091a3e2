#include "io/xdmf.hpp"

#include <filesystem>
#include <sstream>

#include "io/text_file.hpp"

namespace triax::io {
namespace {

const char* number_type(XdmfNumber t) {
  switch (t) {
    case XdmfNumber::float64: return R"(NumberType="Float" Precision="8")";
    case XdmfNumber::int64: return R"(NumberType="Int" Precision="8")";
    case XdmfNumber::int32: return R"(NumberType="Int" Precision="4")";
    case XdmfNumber::uint8: return R"(NumberType="UChar" Precision="1")";
  }
  return "";
}

// "/" + "particles/position" is "/particles/position", not "//...".
std::string below(const std::string& group, const std::string& dataset) {
  return !group.empty() && group.back() == '/' ? group + dataset : group + "/" + dataset;
}

// One HDF DataItem: `indent` spaces, dimensions, type, "file:/path".
void data_item(std::ostringstream& x, const char* indent, const std::string& dims, XdmfNumber type,
               const std::string& file, const std::string& path) {
  x << indent << "<DataItem Dimensions=\"" << dims << "\" Format=\"HDF\" " << number_type(type) << ">" << file
    << ":" << xml_escaped(path) << "</DataItem>\n";
}

void grid(std::ostringstream& x, const std::string& file, const XdmfGrid& g) {
  const bool lines = g.segments.has_value();
  const std::uint64_t elements = lines ? g.segments->count : g.points;
  x << "      <Grid Name=\"" << xml_escaped(g.name) << "\" GridType=\"Uniform\">\n";
  if (lines) {
    x << "        <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << elements
      << "\" NodesPerElement=\"2\">\n";
    data_item(x, "          ", std::to_string(elements) + " 2", g.segments->type, file,
              below(g.group, g.segments->dataset));
    x << "        </Topology>\n";
  } else {
    x << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << elements << "\"/>\n";
  }
  x << "        <Geometry GeometryType=\"XYZ\">\n";
  data_item(x, "          ", std::to_string(g.points) + " 3", XdmfNumber::float64, file,
            below(g.group, "particles/position"));
  x << "        </Geometry>\n";
  for (const XdmfAttribute& a : g.attributes) {
    x << "        <Attribute Name=\"" << xml_escaped(a.name) << "\" AttributeType=\""
      << (a.components == 3 ? "Vector" : "Scalar") << "\" Center=\"" << (lines ? "Cell" : "Node") << "\">\n";
    data_item(x, "          ", std::to_string(elements) + (a.components == 3 ? " 3" : ""), a.type, file,
              below(g.group, a.dataset));
    x << "        </Attribute>\n";
  }
  x << "      </Grid>\n";
}

}  // namespace

std::string xdmf_collection(const std::string& h5_file, const std::vector<XdmfGrid>& grids) {
  std::ostringstream x;
  const std::string file = xml_escaped(h5_file);
  x << "<?xml version=\"1.0\" ?>\n"
    << "<Xdmf Version=\"2.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"states\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
  for (const XdmfGrid& g : grids)
    if (!g.segments || g.segments->count > 0) grid(x, file, g);
  x << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  return x.str();
}

void write_xdmf_beside(const std::string& out, const std::vector<XdmfGrid>& grids) {
  write_text_atomically(sibling_path(out, ".xdmf"),
                        xdmf_collection(std::filesystem::path(out).filename().string(), grids));
}

}  // namespace triax::io
