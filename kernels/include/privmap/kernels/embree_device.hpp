#pragma once
// RAII owner of an Embree device. Embree errors reported through the device's error callback
// are raised as privmap::kernels::EmbreeError at the kernels/ border.

#include <memory>
#include <stdexcept>
#include <string>

namespace privmap::kernels {

namespace detail {
struct EmbreeErrorLog;  // first error reported by the device's callback, guarded by a mutex
}  // namespace detail

class EmbreeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EmbreeDevice {
 public:
  /// config is Embree's device configuration string ("" for defaults). Throws EmbreeError if
  /// Embree cannot create the device (e.g. a malformed config).
  explicit EmbreeDevice(const std::string& config = "");
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  /// The RTCDevice, as an opaque pointer: only kernels/ sources include Embree's headers.
  void* handle() const noexcept { return device_; }

  /// Throws EmbreeError if the device recorded an error since the last call (the first one
  /// wins; later errors until then are dropped), and clears it.
  void throwIfError() const;

 private:
  std::unique_ptr<detail::EmbreeErrorLog> errors_;  // outlives the callback registration
  void* device_ = nullptr;
};

}  // namespace privmap::kernels
