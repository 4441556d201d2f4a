#include "io/lammps_data.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace dem::io {

namespace {

namespace fs = std::filesystem;

// --- mass <-> density ---

constexpr double kSixthPi = std::numbers::pi / 6.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The reader's mass, evaluated in exactly this order: the writer inverts this expression.
double mass_from_density(double density, double d) { return density * kSixthPi * d * d * d; }

// A density that mass_from_density maps back to `mass` bit for bit, when one exists. mass_from_density
// is non-decreasing in the density, so the exact densities form an interval a few ulps from
// mass / volume (each of its four products rounds once): step one ulp at a time towards `mass`. If a
// step jumps over it, no density is exact (about 1 in 4 arbitrary doubles, never a grain_mass(d)):
// take the closer of the last two, which is within 2 ulps of `mass`.
double density_for_mass(double mass, double d) {
  double density = mass / (kSixthPi * d * d * d);
  double previous = density, previous_error = kInf;
  int direction = 0;
  for (int step = 0; step < 64; ++step) {
    const double got = mass_from_density(density, d);
    if (got == mass) return density;
    const int wanted = got < mass ? 1 : -1;
    if (direction != 0 && wanted != direction) return std::fabs(got - mass) < previous_error ? density : previous;
    direction = wanted;
    previous = density;
    previous_error = std::fabs(got - mass);
    density = std::nextafter(density, direction * kInf);
  }
  return previous;
}

// --- families ---

int written_type(Family f) {
  switch (f) {
    case Family::mobile: return 1;
    case Family::frozen_rotating: return 2;
    case Family::frozen_static: return 3;
  }
  throw std::logic_error("written_type: bad family");
}

// A type's family: fixed, or ("frozen") chosen by the cylindrical radius.
struct TypeRule {
  Family family = Family::mobile;
  bool split = false;
};

std::map<int, TypeRule> compile(const LammpsTypeMap& types) {
  std::map<int, TypeRule> rules;
  bool any_split = false;
  for (const auto& [type, name] : types.families) {
    TypeRule r;
    if (name == "mobile") r.family = Family::mobile;
    else if (name == "frozen_rotating") r.family = Family::frozen_rotating;
    else if (name == "frozen_static") r.family = Family::frozen_static;
    else if (name == "frozen") r.split = any_split = true;
    else
      throw InputError("LAMMPS type map: type " + std::to_string(type) + ": unknown family '" + name +
                       "' (expected mobile, frozen_rotating, frozen_static or frozen)");
    rules[type] = r;
  }
  if (any_split && !(types.split_radius >= 0.0 && std::isfinite(types.split_radius)))
    throw InputError("LAMMPS type map: split_radius must be finite and >= 0 for the 'frozen' family");
  return rules;
}

// --- lines and fields ---

// Section keywords of read_data (https://docs.lammps.org/read_data.html, "Format of the body").
constexpr std::string_view kSections[] = {
    "Atoms", "Velocities", "Masses", "Ellipsoids", "Lines", "Triangles", "Bodies", "Bonds", "Angles",
    "Dihedrals", "Impropers", "Atom Type Labels", "Bond Type Labels", "Angle Type Labels",
    "Dihedral Type Labels", "Improper Type Labels", "Pair Coeffs", "PairIJ Coeffs", "Bond Coeffs",
    "Angle Coeffs", "Dihedral Coeffs", "Improper Coeffs", "BondBond Coeffs", "BondAngle Coeffs",
    "MiddleBondTorsion Coeffs", "EndBondTorsion Coeffs", "AngleTorsion Coeffs", "AngleAngleTorsion Coeffs",
    "BondBond13 Coeffs", "AngleAngle Coeffs"};

bool is_section(std::string_view keyword) {
  return std::find(std::begin(kSections), std::end(kSections), keyword) != std::end(kSections);
}

std::vector<std::string_view> split_words(std::string_view s) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (true) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i == s.size()) return words;
    const std::size_t start = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    words.push_back(s.substr(start, i - start));
  }
}

std::string join(const std::vector<std::string_view>& words, std::size_t from = 0) {
  std::string s;
  for (std::size_t k = from; k < words.size(); ++k) (s += s.empty() ? "" : " ") += words[k];
  return s;
}

bool starts_like_number(std::string_view s) {
  return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '+' || s[0] == '.');
}

// from_chars, whole token, with an optional leading '+'.
template <class T>
bool parse_whole(std::string_view s, T& value) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && end == s.data() + s.size();
}

class Reader {
 public:
  Reader(const fs::path& path, const LammpsTypeMap& types)
      : file_(path.string()), rules_(compile(types)), split_radius_(types.split_radius) {
    std::ifstream in(path);
    if (!in) throw InputError(file_ + ": cannot open");
    std::string text;
    if (!std::getline(in, text)) fail(1, "empty file (a LAMMPS data file starts with a title line)");
    line_ = 1;  // the title, skipped
    while (std::getline(in, text)) {
      ++line_;
      take(text);
    }
    finish();
  }

  ParticleStore result() const;

 private:
  enum class Section { header, atoms, velocities, skipped };
  struct Atom {
    long long lammps_id, type;
    double diameter, density;
    Vec3 x, v{}, w{};
    int line, velocity_line = 0;
  };

  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError(file_ + ":" + std::to_string(line) + ": " + message);
  }

  double real(std::string_view token, const char* column) const {
    double v = 0.0;
    if (!parse_whole(token, v) || !std::isfinite(v))
      fail(line_, std::string(column) + " '" + std::string(token) + "' is not a finite number");
    return v;
  }
  long long integer(std::string_view token, const char* column, const char* hint = "") const {
    long long v = 0;
    if (!parse_whole(token, v))
      fail(line_, std::string(column) + " '" + std::string(token) + "' is not an integer" + hint);
    return v;
  }

  void take(std::string_view text) {
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);  // CRLF files
    const std::size_t hash = text.find('#');
    const auto words = split_words(text.substr(0, hash));
    if (expect_blank_) {  // read_data skips the line after a section keyword unread
      if (!words.empty())
        fail(line_, "expected a blank line after the '" + section_name_ + "' line (LAMMPS skips this line)");
      expect_blank_ = false;
      return;
    }
    if (words.empty()) return;
    if (section_ == Section::header && starts_like_number(words[0])) return header_line(words);
    if (const std::string keyword = join(words); is_section(keyword)) {
      const auto comment =
          hash == std::string_view::npos ? std::vector<std::string_view>{} : split_words(text.substr(hash + 1));
      return begin_section(keyword, comment.empty() ? std::string_view{} : comment[0]);
    }
    if (section_ == Section::header || std::isalpha(static_cast<unsigned char>(words[0][0])))
      fail(line_, "unknown section keyword '" + join(words) + "'");
    if (section_ == Section::atoms) atom_line(words);
    if (section_ == Section::velocities) velocity_line(words);
  }

  void header_line(const std::vector<std::string_view>& words) {
    std::size_t n = 0;
    while (n < words.size() && starts_like_number(words[n])) ++n;
    const std::string keyword = join(words, n);
    auto count = [&](const char* what) {
      long long v = 0;
      if (n != 1 || !parse_whole(words[0], v) || v < 0)
        fail(line_, std::string("expected '<count> ") + what + "' with a count >= 0");
      return v;
    };
    if (keyword == "atoms") {
      natoms_ = count("atoms");
      natoms_line_ = line_;
    } else if (keyword == "atom types") {
      ntypes_ = count("atom types");
    } else if (keyword == "avec" || keyword == "bvec" || keyword == "cvec" || keyword == "abc origin") {
      fail(line_, "general triclinic boxes ('" + keyword + "') are not supported: LAMMPS rotates their coordinates");
    }  // other header keywords (bonds, box bounds, tilt factors, ...) are not needed
  }

  void begin_section(const std::string& keyword, std::string_view style) {
    if (section_ == Section::header && natoms_line_ == 0) fail(line_, "the header has no 'N atoms' line");
    section_name_ = keyword;
    expect_blank_ = true;
    if (keyword == "Atoms") {
      if (atoms_line_ != 0)
        fail(line_, "second Atoms section (the first is on line " + std::to_string(atoms_line_) + ")");
      if (!style.empty() && style != "sphere")
        fail(line_, "Atoms section is atom_style '" + std::string(style) + "'; only 'sphere' is supported");
      atoms_line_ = line_;
      section_ = Section::atoms;
    } else if (keyword == "Velocities") {
      if (atoms_line_ == 0) fail(line_, "Velocities section before the Atoms section (LAMMPS needs Atoms first)");
      if (velocities_line_ != 0)
        fail(line_, "second Velocities section (the first is on line " + std::to_string(velocities_line_) + ")");
      velocities_line_ = line_;
      section_ = Section::velocities;
    } else {
      section_ = Section::skipped;
    }
  }

  void atom_line(const std::vector<std::string_view>& c) {
    if (c.size() != 7 && c.size() != 10)
      fail(line_,
           "Atoms line has " + std::to_string(c.size()) +
               " columns; atom_style sphere has 7 (atom-ID atom-type diameter density x y z) or 10 (with ix iy iz)");
    Atom a;
    a.line = line_;
    a.lammps_id = integer(c[0], "atom-ID");
    a.type = integer(c[1], "atom-type", " (type labels are not supported)");
    a.diameter = real(c[2], "diameter");
    a.density = real(c[3], "density");
    a.x = {real(c[4], "x"), real(c[5], "y"), real(c[6], "z")};
    for (std::size_t k = 7; k < c.size(); ++k)
      if (integer(c[k], "image flag") != 0)
        fail(line_,
             "nonzero image flags: the position they mean depends on the periodicity, which a data file "
             "does not record; unwrap the coordinates and write zero image flags");
    if (a.lammps_id < 1 || a.lammps_id > (1LL << 32))
      fail(line_, "atom-ID " + std::to_string(a.lammps_id) + " is outside 1..4294967296");
    if (ntypes_ >= 0 && (a.type < 1 || a.type > ntypes_))
      fail(line_,
           "atom-type " + std::to_string(a.type) + " is outside 1.." + std::to_string(ntypes_) + " ('atom types')");
    if (a.type < std::numeric_limits<int>::min() || a.type > std::numeric_limits<int>::max() ||
        !rules_.contains(static_cast<int>(a.type)))
      fail(line_, "atom-type " + std::to_string(a.type) + " has no family in the LAMMPS type map");
    if (!(a.diameter > 0.0)) fail(line_, "diameter must be > 0 (point particles are not supported)");
    if (!(a.density > 0.0)) fail(line_, "density must be > 0");
    // The mass and inertia the store gets, and their inverses, must be finite numbers > 0: an extreme
    // diameter or density (1e300, 1e-320) overflows or underflows them.
    const double m = mass_from_density(a.density, a.diameter), inertia = grain_inertia(m, a.diameter);
    if (!(std::isfinite(m) && m > 0.0 && std::isfinite(1.0 / m) && std::isfinite(inertia) && inertia > 0.0 &&
          std::isfinite(1.0 / inertia)))
      fail(line_, "diameter " + std::string(c[2]) + " and density " + std::string(c[3]) + " give the mass " +
                      std::to_string(m) + " (density * pi/6 * d^3) and the moment of inertia " + std::to_string(inertia) +
                      ": both must be finite and > 0, with finite inverses");
    if (static_cast<long long>(atoms_.size()) == natoms_)
      fail(line_,
           "more atoms than the header's " + std::to_string(natoms_) + " (line " + std::to_string(natoms_line_) + ")");
    if (const auto [it, fresh] = index_.emplace(a.lammps_id, atoms_.size()); !fresh)
      fail(line_, "duplicate atom-ID " + std::to_string(a.lammps_id) + " (first on line " +
                      std::to_string(atoms_[it->second].line) + ")");
    atoms_.push_back(a);
  }

  void velocity_line(const std::vector<std::string_view>& c) {
    if (c.size() != 7)
      fail(line_, "Velocities line has " + std::to_string(c.size()) +
                      " columns; atom_style sphere has 7 (atom-ID vx vy vz wx wy wz)");
    const long long id = integer(c[0], "atom-ID");
    const Vec3 v{real(c[1], "vx"), real(c[2], "vy"), real(c[3], "vz")};
    const Vec3 w{real(c[4], "wx"), real(c[5], "wy"), real(c[6], "wz")};
    const auto it = index_.find(id);
    if (it == index_.end())
      fail(line_, "Velocities for atom-ID " + std::to_string(id) + ", which the Atoms section does not list");
    Atom& a = atoms_[it->second];
    if (a.velocity_line != 0)
      fail(line_, "second Velocities line for atom-ID " + std::to_string(id) + " (first on line " +
                      std::to_string(a.velocity_line) + ")");
    a.v = v;
    a.w = w;
    a.velocity_line = line_;
    ++velocities_;
  }

  void finish() const {
    if (natoms_line_ == 0) fail(line_, "the header has no 'N atoms' line");
    if (natoms_ > 0 && atoms_line_ == 0)
      fail(line_, "no Atoms section; the header (line " + std::to_string(natoms_line_) + ") says " +
                      std::to_string(natoms_) + " atoms");
    if (static_cast<long long>(atoms_.size()) != natoms_)
      fail(atoms_line_, "Atoms section lists " + std::to_string(atoms_.size()) + " atoms; the header (line " +
                            std::to_string(natoms_line_) + ") says " + std::to_string(natoms_));
    if (velocities_line_ != 0 && velocities_ != atoms_.size())
      fail(velocities_line_, "Velocities section lists " + std::to_string(velocities_) + " of the " +
                                 std::to_string(atoms_.size()) + " atoms (LAMMPS needs one line per atom)");
  }

  Family family_of(const Atom& a) const {
    const TypeRule& r = rules_.at(static_cast<int>(a.type));
    if (!r.split) return r.family;
    return std::hypot(a.x.x, a.x.y) < split_radius_ ? Family::frozen_rotating : Family::frozen_static;
  }

  std::string file_;
  std::map<int, TypeRule> rules_;
  double split_radius_;
  int line_ = 0;
  Section section_ = Section::header;
  std::string section_name_;
  bool expect_blank_ = false;
  long long natoms_ = 0, ntypes_ = -1;
  int natoms_line_ = 0, atoms_line_ = 0, velocities_line_ = 0;
  std::vector<Atom> atoms_;
  std::unordered_map<long long, std::size_t> index_;  // LAMMPS atom-ID -> atoms_ index
  std::size_t velocities_ = 0;
};

ParticleStore Reader::result() const {
  ParticleStore p;
  p.reserve(atoms_.size());
  auto put = [&p](const Atom& a, Family fam) {
    // A grain at rest stays at rest whatever the file says (the drive only moves the rotating ones).
    const bool still = fam == Family::frozen_static;
    p.add(a.x, still ? Vec3{} : a.v, a.diameter, fam, static_cast<std::uint32_t>(a.lammps_id - 1));
    const double m = mass_from_density(a.density, a.diameter);
    p.w.back() = still ? Vec3{} : a.w;
    p.mass.back() = m;
    if (!is_frozen(fam)) {  // frozen grains keep inv_mass = inv_inertia = 0 (particle_store.hpp)
      p.inv_mass.back() = 1.0 / m;
      p.inv_inertia.back() = 1.0 / grain_inertia(m, a.diameter);
    }
  };
  for (const bool frozen : {true, false})  // frozen grains first, file order within each group
    for (const Atom& a : atoms_)
      if (const Family fam = family_of(a); is_frozen(fam) == frozen) put(a, fam);
  return p;
}

}  // namespace

LammpsTypeMap default_lammps_types(double split_radius) {
  LammpsTypeMap t;
  t.families = {{1, "mobile"}, {2, "frozen_rotating"}, {3, "frozen_static"}};
  t.split_radius = split_radius;
  return t;
}

ParticleStore read_lammps_data(const fs::path& path, const LammpsTypeMap& types) {
  return Reader(path, types).result();
}

void write_lammps_data(const fs::path& path, const ParticleStore& p, const std::string& title) {
  Vec3 lo{-0.5, -0.5, -0.5}, hi{0.5, 0.5, 0.5};  // read_data's default box, for an empty store
  if (p.size() > 0) {
    const double margin = 2.0 * p.max_radius();
    lo = {kInf, kInf, kInf};
    hi = -lo;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double r = p.radius[i];
      if (!(r > 0.0 && std::isfinite(r) && p.mass[i] > 0.0 && std::isfinite(p.mass[i]) && is_finite(p.x[i]) &&
            is_finite(p.v[i]) && is_finite(p.w[i])))
        throw std::invalid_argument("write_lammps_data: grain id " + std::to_string(p.id[i]) +
                                    " has a non-finite value or a radius or mass <= 0");
      lo = {std::min(lo.x, p.x[i].x - r), std::min(lo.y, p.x[i].y - r), std::min(lo.z, p.x[i].z - r)};
      hi = {std::max(hi.x, p.x[i].x + r), std::max(hi.y, p.x[i].y + r), std::max(hi.z, p.x[i].z + r)};
    }
    lo -= Vec3{margin, margin, margin};
    hi += Vec3{margin, margin, margin};
  }

  std::string first_line = title;
  std::replace_if(first_line.begin(), first_line.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');

  AtomicPath out(path);
  {
    std::ofstream f(out.temp());
    char buf[256];
    auto line = [&](const char* fmt, auto... values) {
      std::snprintf(buf, sizeof buf, fmt, values...);
      f << buf;
    };
    f << first_line << "\n\n";
    line("%zu atoms\n3 atom types\n\n", p.size());
    line("%.17g %.17g xlo xhi\n", lo.x, hi.x);
    line("%.17g %.17g ylo yhi\n", lo.y, hi.y);
    line("%.17g %.17g zlo zhi\n", lo.z, hi.z);
    if (p.size() > 0) {
      f << "\nAtoms # sphere\n\n";
      for (std::size_t i = 0; i < p.size(); ++i) {
        const double d = 2.0 * p.radius[i];
        line("%llu %d %.17g %.17g %.17g %.17g %.17g\n", static_cast<unsigned long long>(p.id[i]) + 1,
             written_type(p.family[i]), d, density_for_mass(p.mass[i], d), p.x[i].x, p.x[i].y, p.x[i].z);
      }
      f << "\nVelocities\n\n";
      for (std::size_t i = 0; i < p.size(); ++i)
        line("%llu %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<unsigned long long>(p.id[i]) + 1, p.v[i].x,
             p.v[i].y, p.v[i].z, p.w[i].x, p.w[i].y, p.w[i].z);
    }
    if (!f.flush()) throw std::runtime_error("cannot write " + out.temp().string());
  }
  out.commit();
}

}  // namespace dem::io
