#pragma once
// Shared helpers for the test suites: temporary folders and error-message checks.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "privmap/foundation/content_hash.hpp"
#include "privmap/foundation/input_error.hpp"

namespace privmap::test {

/// A fresh folder under the system temp dir, removed with everything in it at scope exit.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("privmap_test_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

/// Runs fn, expects an InputError whose message contains every fragment, and is one line.
inline void expectInputError(const std::function<void()>& fn,
                             std::initializer_list<std::string> fragments) {
  try {
    fn();
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    for (const auto& f : fragments)
      EXPECT_NE(message.find(f), std::string::npos) << "'" << f << "' not in: " << message;
  }
}

/// The fields of one CSV line (no quoting: privmap's numeric tables need none).
inline std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out(1);
  for (const char c : line) {
    if (c == ',')
      out.emplace_back();
    else
      out.back().push_back(c);
  }
  return out;
}

/// A CSV table (header line, then rows) as rows of named fields; a row with another field
/// count than the header is a test failure.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;

  explicit CsvTable(const std::string& text) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    header = splitCsvLine(line);
    while (std::getline(in, line)) {
      const auto fields = splitCsvLine(line);
      EXPECT_EQ(fields.size(), header.size()) << line;
      auto& row = rows.emplace_back();
      for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i)
        row[header[i]] = fields[i];
    }
  }
  /// A field as a number; an empty field (no value) is NaN.
  static double number(const std::string& s) {
    return s.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(s);
  }
};

/// A whole file's bytes (empty when it cannot be read).
inline std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline std::filesystem::path sourceDir() { return PRIVMAP_SOURCE_DIR; }
inline std::filesystem::path testData() { return PRIVMAP_TEST_DATA_DIR; }
inline std::filesystem::path sharedDir() { return PRIVMAP_SHARED_DIR; }
inline std::filesystem::path shippedScene(const std::string& name) {
  return sourceDir() / "scenes" / name;
}

/// Recomputes the trailing XXH3-128 checksum of a privmap binary file after a test forged some
/// of its bytes, so that only the forged meaning is wrong.
inline void reseal(std::string& bytes) {
  const auto seal = hashBytes(std::string_view(bytes).substr(0, bytes.size() - 16)).bytes();
  std::copy(seal.begin(), seal.end(), bytes.end() - 16);
}

}  // namespace privmap::test
