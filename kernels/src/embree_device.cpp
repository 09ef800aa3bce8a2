#include "privmap/kernels/embree_device.hpp"

#include <mutex>

#include "embree_handles.hpp"

namespace privmap::kernels {

namespace detail {

struct EmbreeErrorLog {
  std::mutex mutex;
  RTCError code = RTC_ERROR_NONE;
  std::string message;
};

}  // namespace detail

namespace {

const char* errorName(RTCError code) noexcept {
  switch (code) {
    case RTC_ERROR_NONE:
      return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN:
      return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION:
      return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED:
      return "RTC_ERROR_CANCELLED";
  }
  return "unknown RTCError";
}

// Called by Embree on whichever thread hit the error, possibly several at once. It must not
// throw into Embree, so it only records; throwIfError raises on the caller's side.
void recordError(void* user, RTCError code, const char* message) noexcept {
  auto& log = *static_cast<detail::EmbreeErrorLog*>(user);
  const std::lock_guard lock(log.mutex);
  if (log.code != RTC_ERROR_NONE) return;
  try {
    log.message = message ? message : "";
  } catch (...) {
    log.message.clear();  // keep the code even if the text cannot be stored
  }
  log.code = code;
}

}  // namespace

EmbreeDevice::EmbreeDevice(const std::string& config)
    : errors_(std::make_unique<detail::EmbreeErrorLog>()) {
  RTCDevice device = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (!device) {
    // No device means no callback: the reason is only in the thread's global error slot.
    throw EmbreeError("Embree: rtcNewDevice(\"" + config +
                      "\") failed: " + errorName(rtcGetDeviceError(nullptr)));
  }
  rtcSetDeviceErrorFunction(device, recordError, errors_.get());
  device_ = device;
}

EmbreeDevice::~EmbreeDevice() {
  // Scenes retain the device, so it may outlive us; detach the callback from our log first.
  RTCDevice device = detail::toRTCDevice(device_);
  rtcSetDeviceErrorFunction(device, nullptr, nullptr);
  rtcReleaseDevice(device);
}

void EmbreeDevice::throwIfError() const {
  RTCError code;
  std::string message;
  {
    const std::lock_guard lock(errors_->mutex);
    if (errors_->code == RTC_ERROR_NONE) return;
    code = errors_->code;
    message.swap(errors_->message);
    errors_->code = RTC_ERROR_NONE;
  }
  throw EmbreeError(std::string("Embree error ") + errorName(code) +
                    (message.empty() ? "" : ": " + message));
}

}  // namespace privmap::kernels
