#pragma once
// The generalised distance transform of the parts-based detector (Felzenszwalb &
// Huttenlocher): for every parent cell, the best child placement under a quadratic
// deformation, on a shifted and subsampled output grid. Reproduces the original's
// numerics (float envelope breakpoints, first-found argmax on ties).

#include <array>
#include <cstdint>
#include <vector>

namespace mvreid {

struct DistanceTransformWorkspace {
  std::vector<double> tmp;
  std::vector<int> tmpIy;
  std::vector<int> ptr;
  std::vector<double> tmpT, outT;
  std::vector<int32_t> arg1, arg2;
  std::vector<double> M;
  std::vector<float> ftmp, ftmpT, foutT, fout, costs;
  std::vector<int32_t> arg2T;
  std::vector<int32_t> Ix, Iy;
  std::vector<double> invx, invy;
  std::vector<int> v;
  std::vector<float> z;
};

// score: child scores, rows x cols row-major. w: deformation weights (dx^2, dx, dy^2, dy);
// the result is max over child positions (px, py) of score(py, px) - w0 d^2 - w1 d - w2 e^2 - w3 e
// with d = qx - px, e = qy - py, at qx = offx + i * step (i < lenx), likewise for y.
// Offsets are 0-based. Outputs are leny x lenx row-major; Ix/Iy are 0-based child positions.
void shiftDistanceTransform(const double* score, int rows, int cols, const std::array<double, 4>& w, int offx,
                            int offy, int lenx, int leny, int step, double* M, int32_t* Ix, int32_t* Iy,
                            DistanceTransformWorkspace& ws);

// The transform of one mixture pair plus its co-occurrence bias, maximised into a message:
// where value + bias beats msg (or `first`), msg, the pointers and the mixture are replaced.
void shiftDistanceTransformMax(const double* score, int rows, int cols, const std::array<double, 4>& w, int offx,
                               int offy, int lenx, int leny, int step, double bias, int mixture, bool first,
                               double* msg, int32_t* Ix, int32_t* Iy, int8_t* Ik, DistanceTransformWorkspace& ws);

// The same in single precision (scores within ~1e-6 of the double version; pointers equal
// except at near-ties).
void shiftDistanceTransformMaxF(const float* score, int rows, int cols, const std::array<double, 4>& w, int offx,
                                int offy, int lenx, int leny, int step, double bias, int mixture, bool first,
                                double* msg, int32_t* Ix, int32_t* Iy, int8_t* Ik, DistanceTransformWorkspace& ws);

// The same by the original's algorithm (lower envelope of parabolas, float breakpoints).
// shiftDistanceTransform gives the same maxima by an exact windowed search that vectorises.
void envelopeDistanceTransform(const double* score, int rows, int cols, const std::array<double, 4>& w, int offx,
                               int offy, int lenx, int leny, int step, double* M, int32_t* Ix, int32_t* Iy,
                               DistanceTransformWorkspace& ws);

// Brute-force evaluation of the same maximum (ties: smallest x, then smallest y), for tests.
void bruteForceDistanceTransform(const double* score, int rows, int cols, const std::array<double, 4>& w, int offx,
                                 int offy, int lenx, int leny, int step, double* M, int32_t* Ix, int32_t* Iy);

}  // namespace mvreid
