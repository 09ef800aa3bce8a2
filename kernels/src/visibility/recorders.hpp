#pragma once
// Internal to the visibility kernel: recorders, through which the kernel reports each list it
// traces and each ray it hands to Embree (evaluateRecorded, appendBundleRays) or nothing
// (evaluate: NoRecord compiles away).

#include <algorithm>
#include <cstddef>

#include "privmap/kernels/visibility.hpp"

namespace privmap::kernels::detail {
namespace {

struct NoRecord {
  static constexpr bool kRecords = false;
  void call(bool, const float*, std::size_t) const noexcept {}
  void ray(float, float, float, float, float) const noexcept {}
};

struct Record {
  static constexpr bool kRecords = true;
  RayBatch& batch;
  void call(bool intersect, const float origin[3], std::size_t count) const {
    RayBatch::Call c;
    c.intersect = intersect;
    std::copy(origin, origin + 3, c.origin);
    c.first = batch.dx.size();
    c.count = count;
    batch.calls.push_back(c);
  }
  void ray(float dx, float dy, float dz, float tnear, float tfar) const {
    batch.dx.push_back(dx);
    batch.dy.push_back(dy);
    batch.dz.push_back(dz);
    batch.tnear.push_back(tnear);
    batch.tfar.push_back(tfar);
  }
};

}  // namespace
}  // namespace privmap::kernels::detail
