#include "data/manifest.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/text_reader.h"

namespace dfnf {

namespace {
constexpr const char* kVersionLine = "# dfnf dataset manifest v1";
constexpr const char* kColumns =
    "# mesh\tlevel\tsigma\tdiagonal\tr_avg\tpoints\tfeature\tbalance\tsharp\tseed\trotation\tclean\tnoisy";
}  // namespace

void write_manifest(const std::string& path, const std::vector<ManifestEntry>& entries) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << kVersionLine << "\n" << kColumns << "\n";
    for (const ManifestEntry& e : entries) {
      std::string rotation;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) rotation += fmt::format("{}{}", (r || c) ? "," : "", e.rotation(r, c));
      out << fmt::format("{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\n", e.mesh, e.level, e.sigma, e.diagonal,
                         e.r_avg, e.points, e.feature, e.balance, e.sharp, e.seed, rotation, e.clean, e.noisy);
    }
  });
}

std::vector<ManifestEntry> read_manifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open manifest");
  TextReader text(in, path);
  if (!text.next_line(false) || text.line() != kVersionLine)
    throw Error(path + ":1: not a dfnf manifest (expected '" + std::string(kVersionLine) + "')");
  std::vector<ManifestEntry> entries;
  while (text.next_line()) {
    const auto& t = text.tokens();
    if (t.size() != 13) text.fail(fmt::format("expected 13 tab-separated columns, found {}", t.size()));
    ManifestEntry e;
    e.mesh = std::string(t[0]);
    e.level = text.number(1, "level");
    e.sigma = text.number(2, "sigma");
    e.diagonal = text.number(3, "diagonal");
    e.r_avg = text.number(4, "r_avg");
    e.points = static_cast<size_t>(text.integer(5, "points"));
    e.feature = static_cast<size_t>(text.integer(6, "feature"));
    e.balance = static_cast<size_t>(text.integer(7, "balance"));
    e.sharp = static_cast<size_t>(text.integer(8, "sharp"));
    unsigned long long seed = 0;
    std::istringstream(std::string(t[9])) >> seed;
    e.seed = seed;
    std::stringstream rot{std::string(t[10])};
    std::string cell;
    for (int k = 0; k < 9; ++k) {
      double v = 0;
      if (!std::getline(rot, cell, ',') || !parse_double(cell, v)) text.fail("rotation must be 9 comma-separated numbers");
      e.rotation(k / 3, k % 3) = v;
    }
    e.clean = std::string(t[11]);
    e.noisy = std::string(t[12]);
    entries.push_back(std::move(e));
  }
  return entries;
}

const ManifestEntry& find_manifest_entry(const std::vector<ManifestEntry>& entries, const std::string& mesh, double level,
                                         const std::string& manifest_path) {
  for (const ManifestEntry& e : entries)
    if (e.mesh == mesh && std::abs(e.level - level) < 1e-12) return e;
  throw Error(manifest_path + ": no cloud of mesh '" + mesh + "' at level " + fmt::format("{:g}", level));
}

}  // namespace dfnf
