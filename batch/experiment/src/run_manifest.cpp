#include "privmap/experiment/run_manifest.hpp"

#include <embree3/rtcore_config.h>
#include <ompl/config.h>
#include <oneapi/tbb/version.h>
#include <sys/utsname.h>
#include <unistd.h>
#include <xxhash.h>

#include <Eigen/Core>
#include <ctime>
#include <fstream>
#include <thread>

#include "privmap/scenes/mesh_loader.hpp"

namespace privmap::batch {

namespace {

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown";
}

}  // namespace

nlohmann::json buildInfo() {
  const unsigned xxh = XXH_versionNumber();
  return {
      {"git_revision", gitRevision()},
      {"compiler", std::string("gcc ") + __VERSION__},
      {"libraries",
       {{"embree", RTC_VERSION_STRING},
        {"ompl", std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) +
                     "." + std::to_string(OMPL_PATCH_VERSION)},
        {"tbb", TBB_VERSION_STRING},
        {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                      "." + std::to_string(EIGEN_MINOR_VERSION)},
        {"assimp", scenes::assimpVersion()},
        {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                              std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                              std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
        {"xxhash", std::to_string(xxh / 10000) + "." + std::to_string(xxh / 100 % 100) + "." +
                       std::to_string(xxh % 100)}}}};
}

nlohmann::json machineInfo() {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  utsname u{};
  ::uname(&u);
  return {{"hostname", host},
          {"cpu", cpuModel()},
          {"logical_cores", std::thread::hardware_concurrency()},
          {"os", std::string(u.sysname) + " " + u.release + " " + u.machine}};
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm t{};
  ::gmtime_r(&now, &t);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &t);
  return text;
}

nlohmann::json manifestHeader(std::string_view format, int version) {
  return {{"format", format},
          {"version", version},
          {"created", utcNow()},
          {"build", buildInfo()},
          {"machine", machineInfo()}};
}

}  // namespace privmap::batch
