// Run-time search for data files: $BIOAWARE_MODEL_PATH, then the share/bioaware nearest
// above the binary holding this code (found through dladdr, so installs are relocatable).
#include "bioaware/core/model_path.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>

#include "bioaware/core/error.hpp"

namespace bioaware {
namespace fs = std::filesystem;

namespace {

bool isDirectory(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

/// The share/bioaware folders, in search order (existing only).
std::vector<fs::path> shareFolders() {
  std::vector<fs::path> out;
  const auto add = [&](const fs::path& p) {
    if (isDirectory(p) && std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  };
  if (const char* env = std::getenv("BIOAWARE_MODEL_PATH")) {
    std::string_view rest(env);
    while (!rest.empty()) {
      const auto colon = rest.find(':');
      const fs::path entry(std::string(rest.substr(0, colon)));
      rest = colon == std::string_view::npos ? std::string_view{} : rest.substr(colon + 1);
      if (entry.empty()) continue;
      // A models folder itself stands for its share folder's models; keep it as given.
      add(entry.filename() == "models" ? entry.parent_path() : entry);
      if (entry.filename() != "models") add(entry / "share" / "bioaware");
    }
  }
  // The binary holding this code: a shared library or extension module as dladdr names it;
  // for the main program dladdr gives argv[0], which may lack its folder, so also
  // /proc/self/exe.
  std::vector<fs::path> binaries;
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&shareFolders), &info) != 0 && info.dli_fname != nullptr &&
      std::string_view(info.dli_fname).find('/') != std::string_view::npos) {
    binaries.emplace_back(info.dli_fname);
  }
  binaries.emplace_back("/proc/self/exe");
  for (const auto& binary : binaries) {
    std::error_code ec;
    fs::path here = fs::canonical(binary, ec).parent_path();
    if (ec) continue;
    for (int up = 0; up < 6 && !here.empty(); ++up, here = here.parent_path()) {
      if (isDirectory(here / "share" / "bioaware")) {
        add(here / "share" / "bioaware");
        break;
      }
      if (here == here.root_path()) break;
    }
  }
  return out;
}

std::string searchedText(const std::vector<fs::path>& folders) {
  if (folders.empty()) return "no model folder found (set BIOAWARE_MODEL_PATH to a models folder)";
  std::string s = "searched ";
  for (std::size_t i = 0; i < folders.size(); ++i) s += (i ? ", " : "") + folders[i].string();
  return s;
}

bool hasModelExtension(const fs::path& p) {
  const auto e = p.extension();
  return e == ".yaml" || e == ".yml" || e == ".urdf" || e == ".xml";
}

}  // namespace

std::vector<fs::path> modelSearchPath() {
  std::vector<fs::path> out;
  for (const auto& share : shareFolders()) {
    if (isDirectory(share / "models")) out.push_back(share / "models");
  }
  return out;
}

fs::path findModel(std::string_view name_or_path, const std::string& field) {
  const fs::path given{std::string(name_or_path)};
  if (given.empty()) throw InputError(field, "empty model name");
  if (isFile(given)) return given;
  // A folder where a file is meant: said so, not "no such file" (it exists) nor a search.
  if (!given.is_relative() || given.has_parent_path() || given.has_extension()) {
    if (isDirectory(given)) throw InputError(field, showValue(given.string()) + " is a directory, not a model file");
  }
  const auto folders = modelSearchPath();
  const bool bare = !given.has_parent_path() && !given.has_extension();
  if (!bare) {
    if (given.is_absolute()) throw InputError(field, "no such file " + showValue(given.string()));
    fs::path relative = given;
    if (auto it = relative.begin(); it != relative.end() && *it == "models") {
      fs::path stripped;
      for (++it; it != relative.end(); ++it) stripped /= *it;
      relative = stripped;
    }
    for (const auto& dir : folders) {
      if (isFile(dir / relative)) return dir / relative;
    }
    throw InputError(field, "no such file " + showValue(given.string()) + " (" + searchedText(folders) + ")");
  }
  for (const auto& dir : folders) {
    std::vector<fs::path> hits;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->is_regular_file(ec) && hasModelExtension(it->path()) && it->path().stem() == given) hits.push_back(it->path());
    }
    if (hits.size() == 1) return hits.front();
    if (hits.size() > 1) {
      std::sort(hits.begin(), hits.end());
      std::string list;
      for (const auto& h : hits) list += (list.empty() ? "" : ", ") + fs::relative(h, dir).string();
      throw InputError(field, "model name " + showValue(given.string()) + " is ambiguous in " + dir.string() + ": " + list);
    }
  }
  if (isDirectory(given)) throw InputError(field, showValue(given.string()) + " is a directory, not a model file");
  throw InputError(field, "no model named " + showValue(given.string()) + " (" + searchedText(folders) + ")");
}

fs::path findShareFile(std::string_view relative, const std::string& field) {
  const auto folders = shareFolders();
  for (const auto& dir : folders) {
    if (isFile(dir / std::string(relative))) return dir / std::string(relative);
  }
  throw InputError(field, "no file " + showValue(std::string(relative)) + " (" + searchedText(folders) + ")");
}

}  // namespace bioaware
