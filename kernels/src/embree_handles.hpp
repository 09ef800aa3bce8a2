#pragma once
// Internal to kernels/: the public headers carry Embree objects as void* so that only kernels/
// sources see Embree's headers. These casts are the one place the two views meet.

#include <embree3/rtcore.h>

#include "privmap/kernels/embree_device.hpp"
#include "privmap/kernels/triangle_scene.hpp"

namespace privmap::kernels::detail {

inline RTCDevice toRTCDevice(void* handle) noexcept { return static_cast<RTCDevice>(handle); }
inline RTCScene toRTCScene(void* handle) noexcept { return static_cast<RTCScene>(handle); }

inline RTCDevice rtcDeviceOf(const EmbreeDevice& device) noexcept {
  return toRTCDevice(device.handle());
}
inline RTCScene rtcSceneOf(const TriangleScene& scene) noexcept {
  return toRTCScene(scene.handle());
}

}  // namespace privmap::kernels::detail
