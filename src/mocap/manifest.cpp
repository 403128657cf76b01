#include "motiongen/mocap/manifest.h"

#include <climits>
#include <filesystem>
#include <unordered_map>

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/text.h"

namespace motiongen {

namespace {

std::vector<std::string_view> split_tabs(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t t = line.find('\t', start);
    out.push_back(line.substr(start, t == std::string_view::npos ? std::string_view::npos : t - start));
    if (t == std::string_view::npos) break;
    start = t + 1;
  }
  return out;
}

}  // namespace

const ManifestRow* Manifest::find(const std::string& relative_path) const {
  for (const ManifestRow& r : rows)
    if (r.path == relative_path) return &r;
  return nullptr;
}

const ManifestRow* Manifest::find_file(const std::string& path) const {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path file = fs::absolute(path, ec).lexically_normal(), base = fs::absolute(root, ec).lexically_normal();
  if (const ManifestRow* row = find(file.lexically_relative(base).generic_string())) return row;
  const fs::path resolved = fs::relative(file, base, ec);
  return ec ? nullptr : find(resolved.generic_string());
}

Manifest load_manifest(const std::string& path) { return parse_manifest(read_file(path), path); }

Manifest parse_manifest(const std::string& data, const std::string& path) {
  Manifest m;
  m.root = std::filesystem::path(path).parent_path().string();
  if (m.root.empty()) m.root = ".";
  text::LineReader reader(data);
  std::string_view line;
  std::unordered_map<std::string, std::size_t> col;
  try {
    if (!reader.next(line)) throw Error("empty manifest", path);
    const auto header = split_tabs(line);
    for (std::size_t i = 0; i < header.size(); ++i) col.emplace(std::string(header[i]), i);
    if (!col.count("path")) fail(1, "manifest header has no 'path' column");
    while (reader.next(line)) {
      if (text::trim(line).empty()) continue;
      const int ln = reader.line_number();
      const auto cells = split_tabs(line);
      auto get = [&](const char* name) -> std::string {
        const auto it = col.find(name);
        if (it == col.end() || it->second >= cells.size()) return {};
        return std::string(cells[it->second]);
      };
      ManifestRow r;
      r.path = get("path");
      if (r.path.empty()) fail(ln, "row without a path");
      r.dataset = get("dataset");
      r.subject = get("subject");
      r.trial = get("trial");
      r.style = get("style");
      r.skeleton = get("skeleton");
      long long n = 0;
      double d = 0;
      if (const std::string s = get("frames"); !s.empty()) {
        if (!text::parse_int(s, n)) fail(ln, "frames " + text::quote(s) + " is not an integer");
        r.frames = n;
      }
      // fps may be a note ("unknown (loaders subsample x2)" for text files).
      if (const std::string s = get("fps"); !s.empty() && text::parse_number(s, d) == text::NumberStatus::ok) r.fps = d;
      if (const std::string s = get("values_per_frame"); !s.empty()) {
        if (!text::parse_int(s, n) || n < INT_MIN || n > INT_MAX)
          fail(ln, "values_per_frame " + text::quote(s) + " is not an integer");
        r.values_per_frame = static_cast<int>(n);
      }
      m.rows.push_back(std::move(r));
    }
  } catch (const Error& e) {
    if (!e.file().empty()) throw;
    rethrow_with_file(e, path);
  }
  return m;
}

}  // namespace motiongen
