#include "io/state_file.hpp"

#include <algorithm>
#include <numeric>
#include <array>
#include <optional>
#include <type_traits>

#include "core/input_error.hpp"
#include "io/hdf5.hpp"

namespace triax::io {
namespace {

using dem::kWallCount;
using dem::Vec3;
using hdf5::check;

std::vector<double> flatten(const std::vector<Vec3>& vectors) {
  std::vector<double> flat;
  flat.reserve(3 * vectors.size());
  for (const Vec3& v : vectors) flat.insert(flat.end(), {v[0], v[1], v[2]});
  return flat;
}

std::vector<Vec3> unflatten(const std::vector<double>& flat) {
  std::vector<Vec3> vectors(flat.size() / 3);
  for (std::size_t k = 0; k < vectors.size(); ++k) vectors[k] = Vec3(flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]);
  return vectors;
}

// The writer refuses what System(state) would refuse, so that no artifact
// holds a state that cannot be read back.
void check_writable(const std::string& path, const dem::SystemState& s) {
  const auto refuse = [&](const std::string& what) {
    throw std::invalid_argument(path + ": cannot write the state: " + what);
  };
  const dem::ParticleSet& p = s.particles;
  const std::size_t n = p.size();
  if (p.position.size() != n || p.velocity.size() != n || p.angular_velocity.size() != n || p.fraction.size() != n ||
      p.id.size() != n)
    refuse("particle arrays differ in length");
  if (s.history_pairs.size() != s.history_shear_force.size()) refuse("pair and shear force counts differ");
  for (std::size_t k = 0; k < s.history_pairs.size(); ++k) {
    const dem::Pair& q = s.history_pairs[k];
    if (q.i < 0 || q.i >= q.j || static_cast<std::size_t>(q.j) >= n) refuse("a pair is not i < j < N");
    if (k > 0) {
      const dem::Pair& r = s.history_pairs[k - 1];
      if (!(r.i < q.i || (r.i == q.i && r.j < q.j))) refuse("pairs are not unique and sorted by (i, j)");
    }
  }
}

}  // namespace

void write_state(ArtifactWriter& writer, const std::string& group, const dem::SystemState& s,
                 const std::string& stage, double confining_pressure) {
  check_writable(writer.path(), s);
  writer.write_with([&](hid_t file) {
    using hdf5::write_attribute;
    const hsize_t n = s.particles.size(), m = s.history_pairs.size(), w = kWallCount;
    const hdf5::Id g = hdf5::open_or_create_group(file, group);
    {
      const hdf5::Id particles = hdf5::open_or_create_group(g.get(), "particles");
      const hid_t at = particles.get();
      const dem::ParticleSet& p = s.particles;
      hdf5::write_doubles(at, "position", {n, 3}, flatten(p.position).data(), "m");
      hdf5::write_doubles(at, "radius", {n}, p.radius.data(), "m");
      hdf5::write_doubles(at, "velocity", {n, 3}, flatten(p.velocity).data(), "m/s");
      hdf5::write_doubles(at, "angular_velocity", {n, 3}, flatten(p.angular_velocity).data(), "rad/s");
      std::vector<std::uint8_t> fraction(p.fraction.size());
      std::transform(p.fraction.begin(), p.fraction.end(), fraction.begin(),
                     [](dem::Fraction f) { return static_cast<std::uint8_t>(f); });
      hdf5::write_uint8s(at, "fraction", {n}, fraction.data(), "1");
      hdf5::write_int64s(at, "id", {n}, p.id.data(), "1");
    }
    {
      const hdf5::Id contacts = hdf5::open_or_create_group(g.get(), "contacts");
      std::vector<std::int64_t> pairs;
      pairs.reserve(2 * m);
      for (const dem::Pair& q : s.history_pairs) pairs.insert(pairs.end(), {q.i, q.j});
      hdf5::write_int64s(contacts.get(), "pairs", {m, 2}, pairs.data(), "1");
      hdf5::write_doubles(contacts.get(), "shear_force", {m, 3}, flatten(s.history_shear_force).data(), "N");
    }
    {
      const hdf5::Id walls = hdf5::open_or_create_group(g.get(), "walls");
      const hid_t at = walls.get();
      const dem::Walls& v = s.walls;
      std::array<double, kWallCount> stress{}, target{}, gain{}, cap{};
      std::array<std::uint8_t, kWallCount> servo{};
      for (int k = 0; k < kWallCount; ++k) {
        stress[k] = v.stress(k);
        servo[k] = v.control[k].servo ? 1 : 0;
        target[k] = v.control[k].target_stress;
        gain[k] = v.control[k].gain_factor;
        cap[k] = v.control[k].max_speed;
      }
      const std::array<std::int32_t, kWallCount> count = v.contact_count;  // int is int32 here
      hdf5::write_doubles(at, "position", {w}, v.position.data(), "m");
      hdf5::write_doubles(at, "stress", {w}, stress.data(), "Pa");
      hdf5::write_doubles(at, "velocity", {w}, v.velocity.data(), "m/s");
      hdf5::write_doubles(at, "normal_force", {w}, v.normal_force.data(), "N");
      hdf5::write_doubles(at, "contact_stiffness", {w}, v.contact_stiffness.data(), "N/m");
      hdf5::write_int32s(at, "contact_count", {w}, count.data(), "1");
      hdf5::write_uint8s(at, "servo", {w}, servo.data(), "1");
      hdf5::write_doubles(at, "target_stress", {w}, target.data(), "Pa");
      hdf5::write_doubles(at, "gain_factor", {w}, gain.data(), "1");
      hdf5::write_doubles(at, "max_speed", {w}, cap.data(), "m/s");
    }
    write_attribute(g.get(), "stage", stage);
    write_attribute(g.get(), "friction", s.material.friction);
    write_attribute(g.get(), "confining_pressure", confining_pressure);
    write_attribute(g.get(), "time", s.time);
    write_attribute(g.get(), "step", s.step);
    write_attribute(g.get(), "density", s.material.density);
    write_attribute(g.get(), "stiffness_per_radius", s.material.stiffness_per_radius);
    write_attribute(g.get(), "wall_stiffness", s.material.wall_stiffness);
    write_attribute(g.get(), "damping", s.material.damping);
    // Written only when not the default, so that states made before the
    // option existed keep their bytes.
    if (s.material.stiffness_reading != dem::Material{}.stiffness_reading)
      write_attribute(g.get(), "stiffness_reading", dem::stiffness_reading_name(s.material.stiffness_reading));
    write_attribute(g.get(), "timestep_safety", s.numerics.timestep_safety);
    write_attribute(g.get(), "density_scale", s.numerics.density_scale);
    write_attribute(g.get(), "neighbour_skin", s.numerics.neighbour_skin);
    if (s.numerics.particle_order != dem::Numerics{}.particle_order)
      write_attribute(g.get(), "particle_order", dem::particle_order_name(s.numerics.particle_order));
  });
}

// ---- reading ---------------------------------------------------------------

namespace {

// Reads the datasets of one state group, each checked for presence, type
// and shape before it is read, every complaint naming file and object.
class StateReader {
 public:
  StateReader(const std::string& path, const std::string& group) : path_(path) {
    prefix_ = (group.empty() || group.front() != '/') ? "/" + group : group;
    while (!prefix_.empty() && prefix_.back() == '/') prefix_.pop_back();
    file_ = hdf5::open_for_reading(path);
    group_ = hdf5::open_group_for_reading(path, file_.get(), group);
  }

  [[noreturn]] void refuse(const std::string& what) const { throw InputError(path_ + ": " + what); }

  std::string where(const std::string& relative) const { return prefix_ + "/" + relative; }
  bool has(const std::string& relative) const { return hdf5::exists(file_.get(), where(relative)); }
  hid_t group() const { return group_.get(); }

  // The dataset's shape, refusing a missing one or one of the wrong kind.
  std::vector<hsize_t> shape(const std::string& relative, bool integer) {
    return hdf5::dataset_shape(open(relative, integer).get());
  }

  // The dataset, which must have exactly `expected` shape (`why` says where
  // the expectation comes from), converted to T.
  template <typename T>
  std::vector<T> read(const std::string& relative, const std::vector<hsize_t>& expected, const std::string& why) {
    const bool integer = std::is_integral_v<T>;
    const hdf5::Id dataset = open(relative, integer);
    const std::vector<hsize_t> found = hdf5::dataset_shape(dataset.get());
    if (found != expected)
      refuse(where(relative) + " has shape " + describe(found) + ", expected " + describe(expected) + " (" + why + ")");
    std::size_t count = 1;
    for (const hsize_t d : found) count *= d;
    std::vector<T> data(count);
    try {
      hdf5::read_all(dataset.get(), native<T>(), data.data());
    } catch (const hdf5::Error& error) {  // e.g. a type HDF5 cannot convert
      refuse(where(relative) + " cannot be read: " + error.what());
    }
    return data;
  }

  // A [6] wall dataset; `fallback` fills an optional one that is absent.
  template <typename T>
  std::array<T, kWallCount> wall_values(const std::string& name, std::optional<T> fallback = std::nullopt) {
    std::array<T, kWallCount> values;
    if (fallback && !has("walls/" + name)) {
      values.fill(*fallback);
      return values;
    }
    const auto data = read<T>("walls/" + name, {kWallCount}, "one per wall");
    std::copy(data.begin(), data.end(), values.begin());
    return values;
  }

  double attribute(const std::string& name) {
    if (check(H5Aexists(group(), name.c_str()), "look up attribute " + name) <= 0)
      refuse("attribute " + name + " of " + (prefix_.empty() ? "/" : prefix_) + " is missing: not a specimen state");
    return hdf5::read_double_attribute(group(), name);
  }
  // A string attribute naming one of an enum's values (`named` parses
  // it), `fallback` when absent: a starred item added after states existed.
  template <class Enum>
  Enum named_attribute(const std::string& name, Enum fallback, std::optional<Enum> (*named)(const std::string&),
                       const std::string& expected) {
    if (check(H5Aexists(group(), name.c_str()), "look up attribute " + name) <= 0) return fallback;
    const std::string value = hdf5::read_string_attribute(group(), name);
    const std::optional<Enum> parsed = named(value);
    if (!parsed)
      refuse("attribute " + name + " of " + (prefix_.empty() ? std::string("/") : prefix_) + " is '" + value +
             "'; expected " + expected);
    return *parsed;
  }
  double attribute(const std::string& name, double fallback) {
    return check(H5Aexists(group(), name.c_str()), "look up attribute " + name) > 0
               ? hdf5::read_double_attribute(group(), name)
               : fallback;
  }

 private:
  hdf5::Id open(const std::string& relative, bool integer) {
    if (!has(relative)) refuse(where(relative) + " is missing: not a specimen state");
    hdf5::Id dataset(check(H5Oopen(file_.get(), where(relative).c_str(), H5P_DEFAULT), "open " + where(relative)),
                     H5Oclose);
    if (H5Iget_type(dataset.get()) != H5I_DATASET) refuse(where(relative) + " is not a dataset");
    const H5T_class_t kind = hdf5::dataset_class(dataset.get());
    // Integers read as floats exactly enough for a script's file; floats
    // are not silently truncated to indices or flags.
    if (integer ? kind != H5T_INTEGER : (kind != H5T_FLOAT && kind != H5T_INTEGER))
      refuse(where(relative) + " must hold " + (integer ? "integers" : "numbers"));
    return dataset;
  }

  static std::string describe(const std::vector<hsize_t>& dims) {
    std::string text = "[";
    for (std::size_t k = 0; k < dims.size(); ++k) text += (k ? ", " : "") + std::to_string(dims[k]);
    return text + "]";
  }

  template <typename T>
  static hid_t native() {
    if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
    if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
    if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
    if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
  }

  std::string path_;
  std::string prefix_;  // the group without a trailing '/': "" for the root
  hdf5::Id file_, group_;
};

using hdf5::reading;

dem::SystemState read_state_from(StateReader& in) {
  dem::SystemState s;
  const std::vector<hsize_t> radius_shape = in.shape("particles/radius", false);
  if (radius_shape.size() != 1) in.refuse(in.where("particles/radius") + " must be one-dimensional [N]");
  const hsize_t n = radius_shape[0];
  if (n >= static_cast<hsize_t>(INT32_MAX)) in.refuse("at most 2^31 - 2 particles");
  const std::string per_particle = "one row per particle of " + in.where("particles/radius");
  dem::ParticleSet& p = s.particles;
  p.radius = in.read<double>("particles/radius", {n}, per_particle);
  p.position = unflatten(in.read<double>("particles/position", {n, 3}, per_particle));
  p.velocity = unflatten(in.read<double>("particles/velocity", {n, 3}, per_particle));
  p.angular_velocity = unflatten(in.read<double>("particles/angular_velocity", {n, 3}, per_particle));
  for (const std::uint8_t f : in.read<std::uint8_t>("particles/fraction", {n}, per_particle)) {
    if (f > 1) in.refuse(in.where("particles/fraction") + " must be 0 (coarse) or 1 (fine)");
    p.fraction.push_back(static_cast<dem::Fraction>(f));
  }
  // Ids came in with renumbering (dem/space_order.hpp); a
  // state written before them numbers its particles by index.
  if (in.has("particles/id")) {
    p.id = in.read<std::int64_t>("particles/id", {n}, per_particle);
    if (const std::string fault = dem::id_fault(p.id); !fault.empty())
      in.refuse(in.where("particles/id") + " " + fault);
  } else {
    p.id.resize(n);
    std::iota(p.id.begin(), p.id.end(), std::int64_t{0});
  }

  const std::vector<hsize_t> pair_shape = in.shape("contacts/pairs", true);
  if (pair_shape.size() != 2 || pair_shape[1] != 2) in.refuse(in.where("contacts/pairs") + " must have shape [M, 2]");
  const hsize_t m = pair_shape[0];
  const std::vector<std::int64_t> pairs = in.read<std::int64_t>("contacts/pairs", {m, 2}, "");
  for (hsize_t k = 0; k < m; ++k) {
    const std::int64_t i = pairs[2 * k], j = pairs[2 * k + 1];
    if (i < 0 || i >= j || j >= static_cast<std::int64_t>(n))
      in.refuse(in.where("contacts/pairs") + " row " + std::to_string(k) + " is (" + std::to_string(i) + ", " +
                std::to_string(j) + "), not particle indices i < j < " + std::to_string(n));
    if (k > 0 && !(pairs[2 * k - 2] < i || (pairs[2 * k - 2] == i && pairs[2 * k - 1] < j)))
      in.refuse(in.where("contacts/pairs") + " must be unique and sorted by (i, j)");
    s.history_pairs.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)});
  }
  s.history_shear_force = unflatten(
      in.read<double>("contacts/shear_force", {m, 3}, "one row per pair of " + in.where("contacts/pairs")));

  dem::Walls& w = s.walls;
  w.position = in.wall_values<double>("position");
  const auto stress = in.wall_values<double>("stress");
  w.velocity = in.wall_values<double>("velocity", 0.0);
  w.contact_stiffness = in.wall_values<double>("contact_stiffness", 0.0);
  const auto count = in.wall_values<std::int32_t>("contact_count", 0);
  const dem::WallControl control;
  const auto servo = in.wall_values<std::uint8_t>("servo", 0);
  const auto target = in.wall_values<double>("target_stress", control.target_stress);
  const auto gain = in.wall_values<double>("gain_factor", control.gain_factor);
  const auto cap = in.wall_values<double>("max_speed", control.max_speed);
  const bool has_force = in.has("walls/normal_force");
  const auto force = in.wall_values<double>("normal_force", 0.0);
  for (int k = 0; k < kWallCount; ++k) {
    if (servo[k] > 1) in.refuse(in.where("walls/servo") + " must be 0 or 1");
    w.contact_count[k] = count[k];
    w.control[k] = {servo[k] == 1, target[k], gain[k], cap[k]};
    w.normal_force[k] = has_force ? force[k] : stress[k] * w.area(k);
  }

  const dem::Material material;
  const dem::Numerics numerics;
  s.material.friction = in.attribute("friction");
  s.material.density = in.attribute("density", material.density);
  s.material.stiffness_per_radius = in.attribute("stiffness_per_radius", material.stiffness_per_radius);
  s.material.wall_stiffness = in.attribute("wall_stiffness", material.wall_stiffness);
  s.material.damping = in.attribute("damping", material.damping);
  s.material.stiffness_reading = in.named_attribute("stiffness_reading", dem::Material{}.stiffness_reading,
                                                    dem::stiffness_reading_named, "ball_property or contact_property");
  s.numerics.timestep_safety = in.attribute("timestep_safety", numerics.timestep_safety);
  s.numerics.density_scale = in.attribute("density_scale", numerics.density_scale);
  s.numerics.neighbour_skin = in.attribute("neighbour_skin", numerics.neighbour_skin);
  s.numerics.particle_order =
      in.named_attribute("particle_order", numerics.particle_order, dem::particle_order_named, "z_curve or slabs");
  s.time = in.attribute("time", 0.0);
  if (check(H5Aexists(in.group(), "step"), "look up attribute step") > 0)
    s.step = hdf5::read_uint64_attribute(in.group(), "step");
  return s;
}

}  // namespace

dem::SystemState read_state(const std::string& path, const std::string& group) {
  return reading(path, [&] {
    StateReader in(path, group);
    return read_state_from(in);
  });
}

StateLabel read_state_label(const std::string& path, const std::string& group) {
  return reading(path, [&] {
    StateReader in(path, group);
    if (check(H5Aexists(in.group(), "stage"), "look up attribute stage") <= 0)
      in.refuse("attribute stage of " + group + " is missing: not a specimen state");
    return StateLabel{hdf5::read_string_attribute(in.group(), "stage"), in.attribute("confining_pressure")};
  });
}

}  // namespace triax::io
