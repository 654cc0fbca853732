#pragma once
/// \file
/// The dataset manifest: `manifest.tsv`, one row per noisy cloud, tab-separated, with a
/// '#'-comment header that names the columns and the format version:
///
///   mesh  level  sigma  diagonal  r_avg  points  feature  balance  sharp  seed  rotation  clean  noisy
///
/// level = σ/D; sigma, diagonal (D, unrotated mesh) and r_avg are in the mesh's units;
/// points/feature/balance count noisy points; sharp = |Ψ|; seed is the noise seed; rotation is
/// R row-major as 9 comma-separated numbers (rotated = R·original); clean and noisy are paths
/// relative to the manifest's folder. Numbers are written so they read back exactly.
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"

namespace dfnf {

struct ManifestEntry {
  std::string mesh;
  double level = 0, sigma = 0, diagonal = 0, r_avg = 0;
  size_t points = 0, feature = 0, balance = 0, sharp = 0;
  uint64_t seed = 0;
  Mat3 rotation = Mat3::Identity();
  std::string clean, noisy;
};

/// Atomic write. Throws dfnf::Error on failure.
void write_manifest(const std::string& path, const std::vector<ManifestEntry>& entries);
/// Throws dfnf::Error naming the file and line of a malformed row.
std::vector<ManifestEntry> read_manifest(const std::string& path);

/// The entry of `mesh` at noise `level`; throws dfnf::Error naming `manifest_path` if none.
const ManifestEntry& find_manifest_entry(const std::vector<ManifestEntry>& entries, const std::string& mesh, double level,
                                         const std::string& manifest_path);

}  // namespace dfnf
