#include "cli/manifest_sources.hpp"

#include <filesystem>
#include <map>

#include "cli/command_registry.hpp"
#include "core/error.hpp"

namespace lieshape::cli {

std::vector<study::MotionSource> manifest_sources(const std::string& manifest,
                                                  const std::vector<mocap::ManifestEntry>& entries) {
  const std::filesystem::path folder = std::filesystem::path(manifest).parent_path();
  std::vector<study::MotionSource> sources;
  std::map<std::string, std::string> asf_texts;
  const auto where = [&](const mocap::ManifestEntry& e) { return manifest + ":" + std::to_string(e.line); };
  for (const mocap::ManifestEntry& e : entries) {
    const std::string amc = (folder / e.amc).string();
    if (!std::filesystem::exists(amc)) throw ParseError(manifest, e.line, "amc", "file not found: " + amc);
    if (e.asf == "-") {  // a BVH row: the file holds its own skeleton
      sources.push_back({e.name(), e.label, "-", "", amc, read_file(amc), e.range, 0.0, where(e)});
      continue;
    }
    const std::string asf = (folder / e.asf).string();
    if (!std::filesystem::exists(asf)) throw ParseError(manifest, e.line, "asf", "file not found: " + asf);
    auto it = asf_texts.find(asf);
    if (it == asf_texts.end()) it = asf_texts.emplace(asf, read_file(asf)).first;
    sources.push_back({e.name(), e.label, asf, it->second, amc, read_file(amc), e.range, 0.0, where(e)});
  }
  return sources;
}

}  // namespace lieshape::cli
