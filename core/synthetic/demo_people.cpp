#include "synthetic/demo_people.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "util/error.hpp"

namespace mvreid::synthetic {
namespace {

// Appearance and quarter ovals; the first four are the classic demo's.
std::vector<PersonSpec> everyone() {
  return {
      {"p1", "tall, red shirt, dark blue trousers", 1.88, {40, 40, 200}, {95, 45, 25}, {120, 150, 205},
       {30, 40, 60}, {30, 30, 30}, false, {-0.78, -0.52}, 0.52, 0.27, 1, 0.9},
      {"p2", "green long sleeves, beige trousers", 1.76, {60, 165, 50}, {140, 180, 205}, {95, 125, 175},
       {25, 25, 25}, {60, 60, 120}, true, {0.78, -0.52}, 0.52, 0.27, -1, 0.8},
      {"p3", "blue shirt, black trousers", 1.64, {200, 115, 35}, {38, 38, 38}, {140, 170, 220},
       {80, 170, 215}, {200, 200, 200}, false, {-0.78, 0.52}, 0.52, 0.27, 1, 0.75},
      {"p4", "short, yellow shirt, grey trousers", 1.53, {40, 205, 230}, {135, 130, 128}, {85, 115, 155},
       {40, 70, 110}, {20, 20, 90}, true, {0.78, 0.52}, 0.52, 0.27, -1, 0.65},
      {"p5", "orange shirt, black trousers", 1.71, {30, 120, 240}, {30, 30, 30}, {110, 140, 195},
       {20, 30, 50}, {40, 40, 40}, false, {0, 0}, 0, 0, 1, 0.8},
      {"p6", "tall, purple long sleeves, light blue jeans", 1.82, {140, 50, 120}, {190, 150, 110}, {130, 160, 210},
       {50, 80, 120}, {240, 240, 240}, true, {0, 0}, 0, 0, 1, 0.8},
      {"p7", "white shirt, navy trousers", 1.59, {235, 235, 235}, {90, 40, 20}, {80, 105, 140},
       {15, 15, 15}, {30, 30, 60}, false, {0, 0}, 0, 0, 1, 0.8},
      {"p8", "pink shirt, olive trousers", 1.68, {180, 120, 245}, {50, 110, 100}, {120, 150, 200},
       {60, 110, 160}, {50, 50, 50}, false, {0, 0}, 0, 0, 1, 0.8},
      {"p9", "tall, teal long sleeves, brown trousers", 1.91, {150, 140, 20}, {40, 70, 110}, {100, 130, 185},
       {30, 30, 40}, {20, 20, 20}, true, {0, 0}, 0, 0, 1, 0.8},
      {"p10", "black shirt, khaki trousers", 1.74, {35, 35, 35}, {120, 170, 190}, {140, 170, 220},
       {90, 140, 200}, {70, 50, 40}, false, {0, 0}, 0, 0, 1, 0.8},
      {"p11", "light grey long sleeves, red trousers", 1.62, {190, 190, 190}, {40, 40, 170}, {90, 120, 165},
       {25, 25, 30}, {200, 200, 200}, true, {0, 0}, 0, 0, 1, 0.8},
      {"p12", "lime shirt, charcoal trousers", 1.79, {60, 220, 160}, {60, 60, 60}, {115, 145, 195},
       {35, 45, 70}, {30, 30, 30}, false, {0, 0}, 0, 0, 1, 0.8},
      {"p13", "short, maroon long sleeves, grey jeans", 1.56, {40, 30, 120}, {150, 145, 140}, {105, 135, 180},
       {20, 25, 35}, {120, 60, 30}, true, {0, 0}, 0, 0, 1, 0.8},
      {"p14", "tall, sky-blue shirt, dark green trousers", 1.86, {230, 190, 120}, {40, 80, 30}, {125, 155, 205},
       {70, 100, 140}, {25, 25, 25}, false, {0, 0}, 0, 0, 1, 0.8},
      {"p15", "brown long sleeves, cream trousers", 1.66, {40, 80, 140}, {190, 220, 230}, {95, 125, 170},
       {15, 20, 25}, {60, 60, 60}, true, {0, 0}, 0, 0, 1, 0.8},
      {"p16", "magenta shirt, black trousers", 1.73, {170, 40, 200}, {28, 28, 28}, {135, 165, 215},
       {45, 60, 90}, {220, 220, 220}, false, {0, 0}, 0, 0, 1, 0.8},
  };
}

// The crowd's ovals round the middle of the room, about 0.7 m apart.
constexpr double kOuterA = 1.5, kOuterB = 1.05, kInnerA = 0.7, kInnerB = 0.42;

double ellipsePerimeter(double a, double b) {  // Ramanujan's approximation
  return std::numbers::pi * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
}

}  // namespace

std::vector<PersonSpec> demoPeople(int count) {
  if (count < 1 || count > kMaxDemoPeople)
    throw Error("", "", "people", "expected 1 to " + std::to_string(kMaxDemoPeople) + " people");
  std::vector<PersonSpec> people = everyone();
  people.resize(static_cast<std::size_t>(count));
  if (count <= kQuarterPeople) return people;
  // Each oval gets people in proportion to its length, so the spacing is about even.
  const double outer = ellipsePerimeter(kOuterA, kOuterB), inner = ellipsePerimeter(kInnerA, kInnerB);
  const int onOuter = count - std::max(1, static_cast<int>(std::lround(count * inner / (outer + inner))));
  for (int i = 0; i < count; ++i) {
    PersonSpec& p = people[static_cast<std::size_t>(i)];
    p.centre = Eigen::Vector2d::Zero();
    p.ring = i < onOuter ? 0 : 1;
    p.a = p.ring == 0 ? kOuterA : kInnerA;
    p.b = p.ring == 0 ? kOuterB : kInnerB;
  }
  return people;
}

}  // namespace mvreid::synthetic
