#pragma once
// The label file: a roadmap's edge labels, tied to the roadmap and the scene they came from.
//
// Layout (format 2), little-endian, every section 8-byte aligned:
//   header (128 bytes): magic "PRIVMAPL", u32 version, u32 model (0 rays, 1 analytic),
//     u32 occlusion, u32 flags (bit 0: a blocked-edge mask follows), u64 bundle rays, f64
//     resolution, u64 edges, u64 regions, u64 region entries, u64 metadata bytes, 16-byte roadmap
//     checksum, 16-byte visibility hash (scenes::visibilityHash), u64 total file bytes,
//     u64 cameras, u64 sighting words
//   metadata: region names, then camera names (u32 length + bytes each), zero padding
//   u32 segments[edges], u32 violating[edges]
//   u64 exposed_rays[edges]
//   u64 region_offsets[edges + 1]
//   {u32 region, u32 segments} region_seen[region entries]
//   with flag bit 0: the blocked-edge mask, one bit per edge (edge e: byte e/8, bit e%8),
//     zero-padded to 8 bytes (a crowd instance's labels: the edges its people stand on)
//   with more than one camera: u64 camera_exposed_rays[edges × cameras] (edge-major)
//   u64 sighting_offsets[edges + 1]
//   u32 sighting_words[sighting words] (edge_labels.hpp), zero-padded to 8 bytes
//   16-byte XXH3-128 checksum of every byte before it
// About 32 bytes per edge plus 8 per (edge, region seen) pair and 12 per sighting run of one
// pair. Equal inputs give equal bytes.
//
// Format 1 (privmap before several cameras: a 112-byte header without the last two fields, no
// camera names, no sections after the mask) is still read: one camera named "camera", and
// labels.sightings_known false, so choosing cameras or people asks for a relabel.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "privmap/foundation/content_hash.hpp"
#include "privmap/kernels/visibility.hpp"
#include "privmap/labels/edge_labels.hpp"
#include "privmap/labels/label_focus.hpp"
#include "privmap/roadmap/roadmap_file.hpp"

namespace privmap::batch {

inline constexpr char kLabelMagic[8] = {'P', 'R', 'I', 'V', 'M', 'A', 'P', 'L'};
inline constexpr std::uint32_t kLabelFormatVersion = 2;

/// What labels were computed from and how.
struct LabelInfo {
  ContentHash roadmap_checksum;            ///< the roadmap file's checksum
  ContentHash visibility_hash;             ///< scenes::visibilityHash of the scene and the settings
  kernels::VisibilitySettings visibility;  ///< model, occlusion, rays (tracing is not stored)
  double resolution = 0.0;
  std::vector<std::string> regions;            ///< the scene's region names, in index order
  std::vector<std::string> cameras{"camera"};  ///< the cameras' names, in label order

  /// N of the exposure integral (0 for the analytic model).
  std::uint64_t bundleRays() const noexcept {
    return visibility.model == kernels::VisibilityModel::Rays ? visibility.rays : 0;
  }
};

struct LabelFile {
  LabelInfo info;
  EdgeLabels labels;
  ContentHash checksum;  ///< the file's checksum (set by parseLabels)
};

std::string serializeLabels(const LabelInfo& info, const EdgeLabels& labels);

/// Parses and checks a file's bytes: InputError "<label>: <field>: <problem>" for a wrong
/// magic or version, truncation, a checksum mismatch, or counts that do not add up; and, since
/// a checksum proves only that the bytes are whole, for any record a writer could not have
/// written, naming the first: a model or occlusion flag out of range (occlusion only with
/// rays, no rays with the analytic model), a resolution that is not a finite positive length,
/// a region name that is empty, not UTF-8, holds a control character or repeats, more
/// violating segments than segments (V > L) or per region more than the violating ones, or
/// more exposed rays than N per violating segment.
LabelFile parseLabels(std::string_view bytes, const std::string& label);

/// Writes atomically; returns the size in bytes.
std::size_t saveLabels(const std::filesystem::path& file, const LabelInfo& info,
                       const EdgeLabels& labels);
LabelFile loadLabels(const std::filesystem::path& file);

/// Refuses (InputError "<label>: sightings: ...") labels of format 1, which cannot be seen
/// through a camera subset or a group of people; `why` says what was asked.
void requireSightings(const LabelFile& labels, const std::string& labels_label,
                      const std::string& why);

/// The focus's labels with their info: the chosen cameras' names. Throws InputError naming
/// the file when the focus does not fit or the labels keep no sightings.
LabelFile focusLabelFile(const LabelFile& labels, const std::string& labels_label,
                         const LabelFocus& focus);

/// Refuses (InputError naming both files) labels that were not computed for this roadmap file,
/// or whose segment counts do not follow from its edge lengths.
void requireLabelsForRoadmap(const LabelFile& labels, const std::string& labels_label,
                             const roadmap::Roadmap& roadmap, const std::string& roadmap_label);

/// Refuses (InputError naming both files) labels computed for other privacy regions, camera or
/// occluders than a scene whose scenes::visibilityHash (with the labels' settings) is given.
void requireLabelsForScene(const LabelFile& labels, const std::string& labels_label,
                           const ContentHash& visibility_hash, const std::string& scene_label);

}  // namespace privmap::batch
