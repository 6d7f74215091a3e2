#include "io/xdmf_check.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

#include "io/hdf5.hpp"

namespace triax::io::testing {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// XML: just enough of the well-formedness rules to refuse a broken file.

struct Element {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string text;  // character data directly inside, entities decoded
  std::vector<Element> children;
  int line = 0;

  const std::string* attribute(const std::string& key) const {
    for (const auto& [k, v] : attributes)
      if (k == key) return &v;
    return nullptr;
  }
  std::string attribute_or(const std::string& key, const std::string& fallback) const {
    const std::string* v = attribute(key);
    return v ? *v : fallback;
  }
  std::vector<const Element*> children_named(const std::string& n) const {
    std::vector<const Element*> out;
    for (const Element& c : children)
      if (c.name == n) out.push_back(&c);
    return out;
  }
};

struct XmlError {
  std::string message;
};

class XmlParser {
 public:
  explicit XmlParser(const std::string& text) : s_(text) {}

  Element document() {
    if (s_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;  // a UTF-8 byte order mark
    misc(true);
    if (at_end() || s_[pos_] != '<') fail("no root element");
    Element root = element();
    misc(false);
    if (!at_end()) fail("content after the root element </" + root.name + ">");
    return root;
  }

 private:
  bool at_end() const { return pos_ >= s_.size(); }
  bool starts(const char* t) const { return s_.compare(pos_, std::char_traits<char>::length(t), t) == 0; }
  int line_at(std::size_t p) const {
    return 1 + static_cast<int>(std::count(s_.begin(), s_.begin() + static_cast<std::ptrdiff_t>(std::min(p, s_.size())), '\n'));
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw XmlError{"line " + std::to_string(line_at(pos_)) + ": " + what};
  }
  void skip_space() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  // Past the next `end`, or a failure naming `what` if there is none.
  void skip_past(const char* end, const char* what) {
    const std::size_t e = s_.find(end, pos_);
    if (e == std::string::npos) fail(std::string("unterminated ") + what);
    pos_ = e + std::char_traits<char>::length(end);
  }
  // Whitespace, comments, processing instructions (and, before the root, a
  // DOCTYPE) around the root element.
  void misc(bool before_root) {
    bool doctype_seen = false;
    for (;;) {
      skip_space();
      if (starts("<?")) {
        skip_past("?>", "processing instruction");
      } else if (starts("<!--")) {
        skip_past("-->", "comment");
      } else if (before_root && !doctype_seen && starts("<!DOCTYPE")) {
        doctype();
        doctype_seen = true;
      } else {
        return;
      }
    }
  }
  // <!DOCTYPE Xdmf SYSTEM "Xdmf.dtd" [ ... ]>: skipped, brackets balanced.
  void doctype() {
    int depth = 0;
    for (; !at_end(); ++pos_) {
      const char c = s_[pos_];
      if (c == '[') ++depth;
      if (c == ']') --depth;
      if (c == '>' && depth == 0) {
        ++pos_;
        return;
      }
    }
    fail("unterminated DOCTYPE");
  }
  static bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':'; }
  static bool name_char(char c) {
    return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
  }
  std::string name() {
    if (at_end() || !name_start(s_[pos_])) fail("a name was expected");
    const std::size_t b = pos_;
    while (!at_end() && name_char(s_[pos_])) ++pos_;
    return s_.substr(b, pos_ - b);
  }
  // After '&': the entity's text.
  std::string entity() {
    const std::size_t e = s_.find(';', pos_);
    if (e == std::string::npos || e - pos_ > 10) fail("an '&' that starts no entity (write &amp;)");
    const std::string ref = s_.substr(pos_, e - pos_);
    pos_ = e + 1;
    if (ref == "amp") return "&";
    if (ref == "lt") return "<";
    if (ref == "gt") return ">";
    if (ref == "quot") return "\"";
    if (ref == "apos") return "'";
    if (ref.size() > 1 && ref[0] == '#') {
      const bool hex = ref[1] == 'x';
      unsigned code = 0;
      const char* b = ref.data() + (hex ? 2 : 1);
      const auto [end, error] = std::from_chars(b, ref.data() + ref.size(), code, hex ? 16 : 10);
      if (error != std::errc() || end != ref.data() + ref.size() || code == 0 || code > 0x7f)
        fail("an unsupported character reference &" + ref + ";");
      return std::string(1, static_cast<char>(code));
    }
    fail("an unknown entity &" + ref + ";");
  }
  std::string attribute_value() {
    if (at_end() || (s_[pos_] != '"' && s_[pos_] != '\'')) fail("an attribute value must be quoted");
    const char quote = s_[pos_++];
    std::string v;
    for (;;) {
      if (at_end()) fail("unterminated attribute value");
      const char c = s_[pos_];
      if (c == quote) break;
      if (c == '<') fail("'<' inside an attribute value");
      ++pos_;
      if (c == '&')
        v += entity();
      else
        v += c;
    }
    ++pos_;
    return v;
  }
  Element element() {
    Element e;
    e.line = line_at(pos_);
    ++pos_;  // '<'
    e.name = name();
    for (;;) {
      const std::size_t before = pos_;
      skip_space();
      if (starts("/>")) {
        pos_ += 2;
        return e;
      }
      if (starts(">")) {
        ++pos_;
        break;
      }
      if (pos_ == before) fail("whitespace or '>' expected in <" + e.name + ">");
      const std::string key = name();
      skip_space();
      if (at_end() || s_[pos_] != '=') fail("'=' expected after attribute " + key + " of <" + e.name + ">");
      ++pos_;
      skip_space();
      if (e.attribute(key)) fail("attribute " + key + " given twice in <" + e.name + ">");
      e.attributes.emplace_back(key, attribute_value());
    }
    for (;;) {
      if (at_end()) fail("<" + e.name + "> opened at line " + std::to_string(e.line) + " is never closed");
      if (starts("</")) {
        pos_ += 2;
        const std::string closing = name();
        skip_space();
        if (at_end() || s_[pos_] != '>') fail("'>' expected in </" + closing + ">");
        ++pos_;
        if (closing != e.name)
          fail("</" + closing + "> closes <" + e.name + "> opened at line " + std::to_string(e.line));
        return e;
      }
      if (starts("<!--")) {
        skip_past("-->", "comment");
      } else if (starts("<![CDATA[")) {
        pos_ += 9;
        const std::size_t end = s_.find("]]>", pos_);
        if (end == std::string::npos) fail("unterminated CDATA section");
        e.text += s_.substr(pos_, end - pos_);
        pos_ = end + 3;
      } else if (starts("<?")) {
        skip_past("?>", "processing instruction");
      } else if (s_[pos_] == '<') {
        e.children.push_back(element());
      } else if (s_[pos_] == '&') {
        ++pos_;
        e.text += entity();
      } else {
        e.text += s_[pos_++];
      }
    }
  }

  const std::string& s_;
  std::size_t pos_ = 0;
};

// ---------------------------------------------------------------------------
// Numbers in attributes and text.

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::optional<std::uint64_t> whole_number(const std::string& s) {
  std::uint64_t v = 0;
  const std::string t = trimmed(s);
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || error != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return v;
}

std::optional<std::vector<std::uint64_t>> dimensions(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::uint64_t> dims;
  std::string word;
  while (in >> word) {
    const auto v = whole_number(word);
    if (!v) return std::nullopt;
    dims.push_back(*v);
  }
  if (dims.empty()) return std::nullopt;
  return dims;
}

std::string dims_text(const std::vector<std::uint64_t>& dims) {
  std::string t = "[";
  for (std::size_t k = 0; k < dims.size(); ++k) t += (k ? ", " : "") + std::to_string(dims[k]);
  return t + "]";
}

std::uint64_t product(const std::vector<std::uint64_t>& dims) {
  std::uint64_t n = 1;
  for (const std::uint64_t d : dims) n *= d;
  return n;
}

// ---------------------------------------------------------------------------
// HDF5 types against XDMF's NumberType and Precision.

std::string hdf5_type_text(hid_t type) {
  const H5T_class_t c = H5Tget_class(type);
  const std::size_t bytes = H5Tget_size(type);
  if (c == H5T_FLOAT) return "float" + std::to_string(8 * bytes);
  if (c == H5T_INTEGER) return (H5Tget_sign(type) == H5T_SGN_NONE ? "uint" : "int") + std::to_string(8 * bytes);
  return "a non-numeric type";
}

// "" if the stored type is what the DataItem says, else why not.
std::string type_mismatch(hid_t type, const Element& item) {
  const std::string number = item.attribute_or("NumberType", "Float");
  const bool one_byte = number == "Char" || number == "UChar";
  const std::string precision_text = item.attribute_or("Precision", one_byte ? "1" : "4");
  const auto precision = whole_number(precision_text);
  if (!precision) return "Precision=\"" + precision_text + "\" is not a whole number";
  const H5T_class_t c = H5Tget_class(type);
  const std::size_t bytes = H5Tget_size(type);
  const bool is_signed = c == H5T_INTEGER && H5Tget_sign(type) != H5T_SGN_NONE;
  bool match = false;
  if (number == "Float")
    match = c == H5T_FLOAT && bytes == *precision;
  else if (number == "Int" || number == "UInt")
    match = c == H5T_INTEGER && bytes == *precision && is_signed == (number == "Int");
  else if (one_byte)
    match = c == H5T_INTEGER && bytes == 1 && *precision == 1 && is_signed == (number == "Char");
  else
    return "unknown NumberType=\"" + number + "\"";
  if (match) return "";
  return "NumberType=\"" + number + "\" Precision=\"" + precision_text + "\" but the dataset is " +
         hdf5_type_text(type);
}

// ---------------------------------------------------------------------------
// The checks.

class Checker {
 public:
  explicit Checker(fs::path xdmf) : xdmf_(std::move(xdmf)), folder_(xdmf_.parent_path()) {}

  std::vector<std::string> run() {
    std::ifstream in(xdmf_, std::ios::binary);
    if (!in) return {xdmf_.string() + ": cannot be read"};
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    Element root;
    try {
      root = XmlParser(text).document();
    } catch (const XmlError& e) {
      return {xdmf_.string() + ": not well-formed XML: " + e.message};
    }
    if (root.name != "Xdmf") problem(root, "the root element is <" + root.name + ">, not <Xdmf>");
    check_data_items(root);
    const auto domains = root.children_named("Domain");
    if (domains.empty()) problem(root, "no <Domain>");
    for (const Element* d : domains)
      for (const Element* g : d->children_named("Grid")) check_grid(*g);
    return problems_;
  }

 private:
  // What a DataItem declares, and (HDF) whether the dataset it names is as declared.
  struct Item {
    std::vector<std::uint64_t> dims;
    bool readable = false;  // an existing dataset, or XML text, with the declared shape
  };

  void problem(const Element& e, const std::string& what) {
    problems_.push_back(xdmf_.string() + ":" + std::to_string(e.line) + ": <" + e.name + ">: " + what);
  }

  void check_data_items(const Element& e) {
    if (e.name == "DataItem") items_[&e] = check_item(e);
    for (const Element& c : e.children) check_data_items(c);
  }

  // "file.h5:/path": the file relative to the XDMF file's folder.
  std::optional<std::pair<fs::path, std::string>> hdf_reference(const Element& item) {
    const std::string ref = trimmed(item.text);
    const std::size_t colon = ref.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == ref.size()) {
      problem(item, "\"" + ref + "\" is not of the form file.h5:/path");
      return std::nullopt;
    }
    const fs::path file = ref.substr(0, colon);
    return std::make_pair(file.is_absolute() ? file : folder_ / file, ref.substr(colon + 1));
  }

  Item check_item(const Element& item) {
    Item out;
    const std::string dims_attr = item.attribute_or("Dimensions", "");
    const auto dims = dimensions(dims_attr);
    if (!dims) {
      problem(item, "Dimensions=\"" + dims_attr + "\" is not a list of whole numbers");
      return out;
    }
    out.dims = *dims;
    const std::string item_type = item.attribute_or("ItemType", "Uniform");
    if (item_type != "Uniform") {
      problem(item, "ItemType=\"" + item_type + "\" is not checked by this tool");
      return out;
    }
    const std::string format = item.attribute_or("Format", "XML");
    if (format == "XML") {
      std::istringstream in(item.text);
      std::uint64_t count = 0;
      for (double v; in >> v;) ++count;
      if (!in.eof()) problem(item, "XML data that are not numbers");
      else if (count != product(*dims))
        problem(item, std::to_string(count) + " numbers for Dimensions " + dims_text(*dims));
      else
        out.readable = true;
      return out;
    }
    if (format != "HDF") {
      problem(item, "Format=\"" + format + "\" is not checked by this tool");
      return out;
    }
    const auto ref = hdf_reference(item);
    if (!ref) return out;
    const auto& [file, path] = *ref;
    const std::string where = file.filename().string() + ":" + path;
    if (!fs::is_regular_file(file)) {
      problem(item, where + ": no such file " + file.string());
      return out;
    }
    hdf5::silence_error_printing();
    const hdf5::Id f(H5Fopen(file.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!f.valid()) {
      problem(item, where + ": " + file.string() + " is not an HDF5 file");
      return out;
    }
    if (path.empty() || path[0] != '/' || !hdf5::exists(f.get(), path)) {
      problem(item, where + ": no such dataset in " + file.filename().string());
      return out;
    }
    const hdf5::Id d(H5Dopen2(f.get(), path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.valid()) {
      problem(item, where + ": not a dataset");
      return out;
    }
    const std::vector<hsize_t> shape = hdf5::dataset_shape(d.get());
    const std::vector<std::uint64_t> stored(shape.begin(), shape.end());
    bool fine = true;
    if (stored != *dims) {
      problem(item, where + ": Dimensions " + dims_text(*dims) + " but the dataset is " + dims_text(stored));
      fine = false;
    }
    const hdf5::Id type(H5Dget_type(d.get()), H5Tclose);
    const std::string mismatch = type_mismatch(type.get(), item);
    if (!mismatch.empty()) {
      problem(item, where + ": " + mismatch);
      fine = false;
    }
    out.readable = fine;
    return out;
  }

  // The values of a readable integer DataItem (connectivity).
  std::vector<std::int64_t> integers(const Element& item) {
    std::vector<std::int64_t> v(product(items_.at(&item).dims));
    if (item.attribute_or("Format", "XML") == "XML") {
      std::istringstream in(item.text);
      for (std::int64_t& x : v) in >> x;
      return v;
    }
    const auto ref = hdf_reference(item);
    const hdf5::Id f(H5Fopen(ref->first.string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    const hdf5::Id d(H5Dopen2(f.get(), ref->second.c_str(), H5P_DEFAULT), H5Dclose);
    if (!v.empty()) hdf5::read_all(d.get(), H5T_NATIVE_INT64, v.data());
    return v;
  }

  // The one child named `n` of grid `g` (a problem if none or several).
  const Element* only_child(const Element& g, const std::string& n, const std::string& grid) {
    const auto c = g.children_named(n);
    if (c.size() == 1) return c.front();
    problem(g, grid + ": " + std::to_string(c.size()) + " <" + n + "> elements, one expected");
    return nullptr;
  }
  const Element* data_item_of(const Element& e, const std::string& grid) { return only_child(e, "DataItem", grid); }

  void check_grid(const Element& g) {
    const std::string grid = "Grid \"" + g.attribute_or("Name", "") + "\"";
    const std::string type = g.attribute_or("GridType", "Uniform");
    if (type == "Collection" || type == "Tree") {
      for (const Element* c : g.children_named("Grid")) check_grid(*c);
      return;
    }
    if (type != "Uniform") {
      problem(g, grid + ": GridType=\"" + type + "\" is not checked by this tool");
      return;
    }
    // Geometry: N points.
    std::optional<std::uint64_t> points;
    if (const Element* geometry = only_child(g, "Geometry", grid)) {
      const std::string kind = geometry->attribute_or("GeometryType", "XYZ");
      if (kind != "XYZ") {
        problem(*geometry, grid + ": GeometryType=\"" + kind + "\" is not checked by this tool");
      } else if (const Element* item = data_item_of(*geometry, grid)) {
        const std::vector<std::uint64_t>& dims = items_.at(item).dims;
        if (dims.size() == 2 && dims[1] == 3)
          points = dims[0];
        else if (!dims.empty())
          problem(*item, grid + ": XYZ geometry of Dimensions " + dims_text(dims) + ", not [N, 3]");
      }
    }
    // Topology: E elements of nodes below N.
    std::optional<std::uint64_t> elements;
    if (const Element* topology = only_child(g, "Topology", grid)) elements = check_topology(*topology, grid, points);
    // Attributes: one row per node or per element.
    for (const Element* a : g.children_named("Attribute")) {
      const Element* item = data_item_of(*a, grid);
      if (!item || items_.at(item).dims.empty()) continue;
      const std::vector<std::uint64_t>& dims = items_.at(item).dims;
      const std::string name = grid + " Attribute \"" + a->attribute_or("Name", "") + "\"";
      const std::string center = a->attribute_or("Center", "Node");
      const std::optional<std::uint64_t> rows = center == "Node" ? points : center == "Cell" ? elements : std::nullopt;
      if (center != "Node" && center != "Cell")
        problem(*a, name + ": Center=\"" + center + "\" is not checked by this tool");
      else if (rows && dims[0] != *rows)
        problem(*item, name + ": " + std::to_string(dims[0]) + " rows for " + std::to_string(*rows) +
                           (center == "Node" ? " points" : " elements"));
      const std::string kind = a->attribute_or("AttributeType", "Scalar");
      const std::uint64_t components = dims.size() == 1 ? 1 : product(dims) / std::max<std::uint64_t>(dims[0], 1);
      const std::map<std::string, std::uint64_t> expected = {{"Scalar", 1}, {"Vector", 3}, {"Tensor", 9}};
      const auto e = expected.find(kind);
      if (e == expected.end())
        problem(*a, name + ": AttributeType=\"" + kind + "\" is not checked by this tool");
      else if (dims[0] > 0 && components != e->second)
        problem(*item, name + ": " + kind + " with Dimensions " + dims_text(dims));
    }
  }

  std::optional<std::uint64_t> check_topology(const Element& t, const std::string& grid,
                                              std::optional<std::uint64_t> points) {
    const std::string kind = t.attribute_or("TopologyType", "");
    const std::string count_text = t.attribute_or("NumberOfElements", "");
    const auto elements = whole_number(count_text);
    if (!elements) {
      problem(t, grid + ": NumberOfElements=\"" + count_text + "\" is not a whole number");
      return std::nullopt;
    }
    const std::string* nodes_text = t.attribute("NodesPerElement");
    std::optional<std::uint64_t> nodes = nodes_text ? whole_number(*nodes_text) : std::nullopt;
    if (nodes_text && !nodes) problem(t, grid + ": NodesPerElement=\"" + *nodes_text + "\" is not a whole number");
    if (kind == "Polyvertex" && !nodes_text) nodes = 1;
    if (kind == "Polyline" && !nodes_text) problem(t, grid + ": a Polyline needs NodesPerElement");
    const auto items = t.children_named("DataItem");
    if (items.empty()) {
      if (kind != "Polyvertex") problem(t, grid + ": " + kind + " without connectivity");
      else if (points && *elements > *points)
        problem(t, grid + ": " + std::to_string(*elements) + " vertices of " + std::to_string(*points) + " points");
      return elements;
    }
    if (items.size() > 1) {
      problem(t, grid + ": " + std::to_string(items.size()) + " connectivity DataItems");
      return elements;
    }
    const Element& item = *items.front();
    const Item& c = items_.at(&item);
    if (c.dims.empty() || !nodes) return elements;
    const bool shaped = c.dims == std::vector<std::uint64_t>{*elements, *nodes} ||
                        (c.dims.size() == 1 && c.dims[0] == *elements * *nodes);
    if (!shaped) {
      problem(item, grid + ": connectivity of Dimensions " + dims_text(c.dims) + " for NumberOfElements=\"" +
                        std::to_string(*elements) + "\" NodesPerElement=\"" + std::to_string(*nodes) + "\"");
      return elements;
    }
    if (!c.readable || !points) return elements;
    const std::vector<std::int64_t> indices = integers(item);
    for (std::size_t k = 0; k < indices.size(); ++k)
      if (indices[k] < 0 || static_cast<std::uint64_t>(indices[k]) >= *points) {
        problem(item, grid + ": connectivity entry " + std::to_string(k) + " is " + std::to_string(indices[k]) +
                          ", outside the " + std::to_string(*points) + " points");
        break;  // one is enough to fail; thousands would drown the message
      }
    return elements;
  }

  fs::path xdmf_, folder_;
  std::vector<std::string> problems_;
  std::map<const Element*, Item> items_;
};

}  // namespace

std::vector<std::string> xdmf_problems(const std::filesystem::path& xdmf) { return Checker(xdmf).run(); }

std::string xdmf_problem_text(const std::vector<std::string>& problems) {
  std::string t;
  for (const std::string& p : problems) t += p + "\n";
  return t;
}

}  // namespace triax::io::testing
