#include "visibility/buffers.hpp"

#include <cmath>

#include "visibility/tile_job.hpp"

namespace privmap::kernels::detail {

VisibilityBuffers::VisibilityBuffers(std::size_t regions, std::size_t padded_regions,
                                     std::size_t rays) {
  meets.resize(padded_regions);
  for (auto* v : {&count, &tile_slots}) v->resize(regions);
  region.resize(padded_regions);
  for (auto* v : {&cx, &cy, &cz, &q}) v->resize(regions);
  for (auto* v : {&wx, &wy, &wz, &cos_disc, &sin_disc}) v->resize(regions);
  overlap.resize(regions * (rays / kTile));
  tile_any.resize(rays / kTile);
  tiles.resize(rays / kTile);
  const std::size_t words = (rays / kTile + 63) / 64;
  slot_bits.resize(regions * words);
  tile_bits.resize(words);
  for (auto* v : {&dx, &dy, &dz, &t_first, &t_last, &answers}) v->resize(rays + kTile);
  for (auto* v : {&index, &meta}) v->resize(rays + kTile);
  list.resize(rays + kTile);
  for (auto* v : {&second_dx, &second_dy, &second_dz, &second_tnear, &second_tfar}) v->resize(rays);
}

std::size_t VisibilityBuffers::capacity() const noexcept {
  std::size_t c = overlap.capacity() + meets.capacity() + tile_any.capacity() +
                  slot_bits.capacity() + tile_bits.capacity();
  for (const auto* v : {&region, &count, &tile_slots, &tiles, &index, &meta, &list})
    c += v->capacity();
  for (const auto* v : {&cx, &cy, &cz, &q, &dx, &dy, &dz, &t_first, &t_last, &answers, &second_dx,
                        &second_dy, &second_dz, &second_tnear, &second_tfar})
    c += v->capacity();
  for (const auto* v : {&wx, &wy, &wz, &cos_disc, &sin_disc}) c += v->capacity();
  return c;
}

void VisibilityBuffersDeleter::operator()(VisibilityBuffers* buffers) const noexcept {
  delete buffers;
}

void prepareSlot(VisibilityBuffers& b, std::size_t s, std::uint32_t r, const RegionSpheres& regions,
                 const Eigen::Vector3d& apex, const Eigen::Matrix3d& frame) noexcept {
  const Eigen::Vector3d v(regions.x[r] - apex.x(), regions.y[r] - apex.y(),
                          regions.z[r] - apex.z());
  const Eigen::Vector3d c = frame.transpose() * v;
  const double rho = regions.r[r];
  const double d2 = c.squaredNorm();
  const double q = d2 - rho * rho;
  b.region[s] = r;
  b.cx[s] = static_cast<float>(c.x());
  b.cy[s] = static_cast<float>(c.y());
  b.cz[s] = static_cast<float>(c.z());
  b.q[s] = static_cast<float>(q);
  b.count[s] = 0;
  if (q <= 0.0 || b.q[s] <= 0.0f) {  // apex inside: every direction enters at once
    b.cos_disc[s] = -2.0;
    b.sin_disc[s] = 0.0;
    b.wx[s] = b.wy[s] = 0.0;
    b.wz[s] = 1.0;
    return;
  }
  const double d = std::sqrt(d2);
  b.wx[s] = c.x() / d;
  b.wy[s] = c.y() / d;
  b.wz[s] = c.z() / d;
  b.cos_disc[s] = std::sqrt(q) / d;
  b.sin_disc[s] = rho / d;
}

void writeResult(const VisibilityBuffers& b, std::size_t slots, std::uint32_t exposed,
                 std::size_t bundle_size, PoseVisibility& out) noexcept {
  std::size_t seen = 0;
  out.seen.resize(slots);
  out.rays_seen.resize(slots);
  for (std::size_t s = 0; s < slots; ++s) {
    out.seen[seen] = b.region[s];
    out.rays_seen[seen] = b.count[s];
    seen += b.count[s] > 0 ? 1 : 0;
  }
  out.seen.resize(seen);
  out.rays_seen.resize(seen);
  out.rays_exposed = exposed;
  out.exposure = static_cast<double>(exposed) / static_cast<double>(bundle_size);
}

void clearResult(PoseVisibility& out) noexcept {
  out.seen.clear();
  out.rays_seen.clear();
  out.rays_exposed = 0;
  out.exposure = 0.0;
  out.rays_traced = 0;
}

}  // namespace privmap::kernels::detail
