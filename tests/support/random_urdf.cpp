#include "random_urdf.hpp"

#include <cmath>
#include <random>
#include <sstream>
#include <vector>

namespace servowalk::testing {

namespace {

struct Generator {
  std::mt19937 rng;
  std::uniform_real_distribution<double> unit{-1.0, 1.0};
  std::uniform_real_distribution<double> positive{0.05, 0.4};

  std::string inertial() {
    const double mass = positive(rng) * 10.0;
    const double a = positive(rng);
    const double b = positive(rng);
    const double c = positive(rng);
    std::ostringstream out;
    out << "<inertial><origin xyz=\"" << 0.1 * unit(rng) << ' ' << 0.1 * unit(rng) << ' '
        << 0.1 * unit(rng) << "\" rpy=\"" << unit(rng) << ' ' << unit(rng) << ' ' << unit(rng)
        << "\"/><mass value=\"" << mass << "\"/><inertia ixx=\"" << mass * (b * b + c * c) / 12
        << "\" iyy=\"" << mass * (a * a + c * c) / 12 << "\" izz=\"" << mass * (a * a + b * b) / 12
        << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
    return out.str();
  }

  std::string origin() {
    std::ostringstream out;
    out << "<origin xyz=\"" << 0.3 * unit(rng) << ' ' << 0.3 * unit(rng) << ' ' << 0.3 * unit(rng)
        << "\" rpy=\"" << 2 * unit(rng) << ' ' << unit(rng) << ' ' << 2 * unit(rng) << "\"/>";
    return out.str();
  }

  std::string axis() {
    std::ostringstream out;
    out << "<axis xyz=\"" << unit(rng) << ' ' << unit(rng) << ' ' << unit(rng) << "\"/>";
    return out.str();
  }
};

}  // namespace

std::string randomTreeUrdf(std::uint32_t seed, int links, bool mimic) {
  Generator gen{std::mt19937(seed)};
  // The mimic draws have their own generator, so a tree without them is the same tree.
  Generator mimic_gen{std::mt19937(seed + 7919U)};
  std::uniform_int_distribution<int> kind(0, 9);
  std::vector<int> moving;
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<robot name=\"random_" << seed << "\">\n";
  out << "<link name=\"link0\">" << gen.inertial() << "</link>\n";
  for (int i = 1; i < links; ++i) {
    const int parent = std::uniform_int_distribution<int>(std::max(0, i - 4), i - 1)(gen.rng);
    const int k = kind(gen.rng);
    const char* type = k < 5 ? "revolute" : k < 6 ? "continuous" : k < 8 ? "prismatic" : "fixed";
    const bool massless = k == 9;
    out << "<link name=\"link" << i << "\">" << (massless ? "" : gen.inertial()) << "</link>\n";
    out << "<joint name=\"joint" << i << "\" type=\"" << type << "\"><parent link=\"link" << parent
        << "\"/><child link=\"link" << i << "\"/>" << gen.origin() << gen.axis()
        << "<limit lower=\"-1.5\" upper=\"1.5\" velocity=\"5\" effort=\"50\"/>";
    // A mimic of an earlier moving joint, itself perhaps a mimic.
    if (mimic && k < 8 && !moving.empty() &&
        std::uniform_int_distribution<int>(0, 2)(mimic_gen.rng) == 0) {
      const int leader =
          moving[std::uniform_int_distribution<std::size_t>(0, moving.size() - 1)(mimic_gen.rng)];
      const double sign = mimic_gen.unit(mimic_gen.rng) < 0.0 ? -1.0 : 1.0;
      out << "<mimic joint=\"joint" << leader << "\" multiplier=\""
          << sign * (0.5 + 0.5 * std::abs(mimic_gen.unit(mimic_gen.rng))) << "\" offset=\""
          << 0.2 * mimic_gen.unit(mimic_gen.rng) << "\"/>";
    }
    if (k < 8) {
      moving.push_back(i);
    }
    out << "</joint>\n";
  }
  out << "</robot>\n";
  return out.str();
}

}  // namespace servowalk::testing
