#include "bioloc/core/field_interpolation.hpp"

namespace bioloc {
namespace {

struct SampleBuffers {
  double* u;
  double* v;
  double* a;
  double* b;
  double* c00;
  double* c10;
  double* c01;
  double* c11;
  std::uint8_t* far;
  double* value;
  double* grad_x;
  double* grad_y;
};

// The stages of interpolateField() over all endpoints, each operation on the same operands
// as there. Cloned for AVX2 where the CPU has it (4 doubles per instruction, std::floor in
// one); no FMA, so both clones round alike.
__attribute__((target_clones("avx2", "default"))) void sampleStages(
    const LikelihoodGrid& field, const Pose2D& pose, const double* end_x, const double* end_y,
    std::size_t n, const SampleBuffers& o) {
  const GridGeometry& g = field.geometry();
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = pose.x + c * end_x[k] - s * end_y[k];
    const double y = pose.y + s * end_x[k] + c * end_y[k];
    o.u[k] = (x - g.origin_x) / g.resolution - 0.5;
    o.v[k] = (y - g.origin_y) / g.resolution - 0.5;
  }
  const auto outside = static_cast<double>(field.outside_value);
  const float* cells = field.values.cells.data();
  for (std::size_t k = 0; k < n; ++k) {
    const double u = o.u[k];
    const double v = o.v[k];
    o.far[k] = std::abs(u) < 1e9 && std::abs(v) < 1e9 ? 0 : 1;
    if (o.far[k] != 0) {
      // Finite stand-ins; the blend below takes interpolateField()'s far-off answer.
      o.a[k] = 0.0;
      o.b[k] = 0.0;
      o.c00[k] = o.c10[k] = o.c01[k] = o.c11[k] = 0.0;
      continue;
    }
    const double fu = std::floor(u);
    const double fv = std::floor(v);
    const int i = static_cast<int>(fu);
    const int j = static_cast<int>(fv);
    o.a[k] = u - fu;
    o.b[k] = v - fv;
    if (i >= 0 && j >= 0 && i + 1 < g.width && j + 1 < g.height) {
      const float* row = cells + static_cast<std::ptrdiff_t>(j) * g.width + i;
      o.c00[k] = row[0];
      o.c10[k] = row[1];
      o.c01[k] = row[g.width];
      o.c11[k] = row[g.width + 1];
    } else {
      const auto cell = [&](int ix, int iy) -> double {
        const CellIndex ci{ix, iy};
        return g.contains(ci) ? cells[g.offset(ci)] : outside;
      };
      o.c00[k] = cell(i, j);
      o.c10[k] = cell(i + 1, j);
      o.c01[k] = cell(i, j + 1);
      o.c11[k] = cell(i + 1, j + 1);
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double a = o.a[k];
    const double b = o.b[k];
    const double v00 = o.c00[k];
    const double v10 = o.c10[k];
    const double v01 = o.c01[k];
    const double v11 = o.c11[k];
    const double gx = ((1.0 - b) * (v10 - v00) + b * (v11 - v01)) / g.resolution;
    const double gy = ((1.0 - a) * (v01 - v00) + a * (v11 - v10)) / g.resolution;
    const double f = (1.0 - b) * ((1.0 - a) * v00 + a * v10) + b * ((1.0 - a) * v01 + a * v11);
    const bool far = o.far[k] != 0;
    o.grad_x[k] = far ? 0.0 : gx;
    o.grad_y[k] = far ? 0.0 : gy;
    o.value[k] = far ? outside : f;
  }
}

}  // namespace

void FieldSampler::sample(const LikelihoodGrid& field, const Pose2D& pose,
                          std::span<const double> end_x, std::span<const double> end_y) {
  const std::size_t n = end_x.size();
  for (std::vector<double>* buffer :
       {&u_, &v_, &a_, &b_, &c00_, &c10_, &c01_, &c11_, &value_, &grad_x_, &grad_y_}) {
    buffer->resize(n);
  }
  far_.resize(n);
  sampleStages(field, pose, end_x.data(), end_y.data(), n,
               {u_.data(), v_.data(), a_.data(), b_.data(), c00_.data(), c10_.data(), c01_.data(),
                c11_.data(), far_.data(), value_.data(), grad_x_.data(), grad_y_.data()});
}

}  // namespace bioloc
