#include "motiongen/data/index.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

#include "data/file_facts.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/bvh.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/text.h"

namespace motiongen::data {

namespace fs = std::filesystem;

void IndexSettings::validate() const {
  std::error_code ec;
  if (dir.empty() || !fs::is_directory(dir, ec)) throw Error("not a folder", dir);
  if (threads < 1) throw Error("threads must be 1 or more");
}

namespace {

struct Row {
  std::string path, dataset, subject, trial, style, skeleton, endings, sha, notes;
  long long frames = -1;  // -1: an ASF (no motion columns)
  double fps = 0;
  int values = 0;
  std::size_t bytes = 0;
  std::string error;  // non-empty: skipped
};

std::map<std::string, std::string> read_labels(const std::string& path) {
  std::map<std::string, std::string> out;
  if (path.empty()) return out;
  const std::string text = read_file(path);
  text::LineReader r(text);
  std::string_view line;
  int n = 0;
  while (r.next(line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab = line.find('\t');
    if (tab == std::string_view::npos) throw Error("expected TRIAL<TAB>STYLE", path, n);
    out[std::string(line.substr(0, tab))] = std::string(line.substr(tab + 1));
  }
  return out;
}

std::string dataset_of(const std::string& rel, const std::string& given) {
  if (!given.empty()) return given;
  const std::string top = rel.substr(0, rel.find('/'));
  if (top == rel) return "";
  std::string lower = top;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "cmu" || lower == "hdm05") {
    for (char& c : lower) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return lower;
  }
  return top;
}

// The ASF for an AMC stem: the longest '_'-prefix that names an ASF, in the
// AMC's folder first, then anywhere in the tree.
std::string asf_for(const std::string& rel, const std::multimap<std::string, std::string>& asf_by_stem) {
  const fs::path p(rel);
  const std::string stem = p.stem().string(), folder = p.parent_path().string();
  for (std::size_t cut = stem.size(); cut != std::string::npos && cut > 0;
       cut = cut == 0 ? std::string::npos : stem.rfind('_', cut - 1)) {
    const std::string prefix = stem.substr(0, cut);
    const auto [lo, hi] = asf_by_stem.equal_range(prefix);
    for (auto it = lo; it != hi; ++it)
      if (fs::path(it->second).parent_path().string() == folder) return it->second;
    if (lo != hi) return lo->second;
    if (cut == 0) break;
  }
  return "";
}

}  // namespace

IndexReport index_folder(const IndexSettings& s, const std::function<void(int, int)>& progress) {
  s.validate();
  const std::map<std::string, std::string> labels = read_labels(s.labels);
  std::vector<std::string> files;
  std::multimap<std::string, std::string> asf_by_stem;
  for (const auto& entry : fs::recursive_directory_iterator(s.dir)) {
    if (!entry.is_regular_file() || is_temporary_file(entry.path().string())) continue;
    const std::string ext = extension_of(entry.path().string());
    if (ext != "asf" && ext != "amc" && ext != "bvh") continue;
    const std::string rel = fs::relative(entry.path(), s.dir).generic_string();
    files.push_back(rel);
  }
  std::sort(files.begin(), files.end());
  for (const std::string& rel : files)  // in path order, so the same tree gives the same choices everywhere
    if (extension_of(rel) == "asf") asf_by_stem.emplace(fs::path(rel).stem().string(), rel);
  std::vector<std::string> asf_paths;
  for (const auto& [stem, path] : asf_by_stem) asf_paths.push_back(path);
  std::sort(asf_paths.begin(), asf_paths.end());

  std::vector<Row> rows(files.size());
  std::atomic<int> next{0}, done{0};
  std::mutex progress_mutex;
  const int total = static_cast<int>(files.size());
  const auto work = [&] {
    for (int i = next++; i < total; i = next++) {
      Row& r = rows[static_cast<std::size_t>(i)];
      r.path = files[static_cast<std::size_t>(i)];
      r.dataset = dataset_of(r.path, s.dataset);
      const std::string full = (fs::path(s.dir) / r.path).string();
      const std::string ext = extension_of(r.path), stem = fs::path(r.path).stem().string();
      try {
        const std::string data = read_file(full);
        r.sha = sha256_hex(data);
        r.bytes = data.size();
        r.endings = line_endings(data);
        if (ext == "asf") {
          parse_asf(data);  // checked
          r.subject = stem;
          r.style = "skeleton (ASF)";
        } else if (ext == "amc") {
          r.skeleton = asf_for(r.path, asf_by_stem);
          Clip clip;
          if (!r.skeleton.empty()) {
            clip = parse_amc(data, load_asf((fs::path(s.dir) / r.skeleton).string()));
          } else {
            // No ASF of its own (CMU subjects share one skeleton topology): the
            // first ASF of the same top folder that reads it, as data fetch does.
            const std::string top = r.path.substr(0, r.path.find('/') + 1);
            for (const std::string& candidate : asf_paths) {
              if (candidate.rfind(top, 0) != 0) continue;
              try {
                clip = parse_amc(data, load_asf((fs::path(s.dir) / candidate).string()));
                r.skeleton = candidate;
                break;
              } catch (const Error&) {
              }
            }
            if (r.skeleton.empty()) throw Error("no ASF in the tree reads this AMC", full);
            r.notes = "no ASF of its own; read with " + r.skeleton;
          }
          r.frames = clip.frames();
          r.fps = clip.fps();
          r.values = clip.channels();
          // CMU-style "35_01": subject 35; else the ASF's stem when the name starts with it.
          const std::string asf_stem = fs::path(r.skeleton).stem().string();
          r.subject = r.notes.empty() ? asf_stem : stem.substr(0, stem.find('_'));
          const std::string rest = stem.rfind(r.subject + "_", 0) == 0 ? stem.substr(r.subject.size() + 1) : stem;
          r.trial = rest;
          const auto label = labels.find(r.subject + "_" + rest);
          r.style = label != labels.end() ? label->second : labels.count(stem) ? labels.at(stem) : "unknown";
        } else {
          const Clip clip = parse_bvh(data);
          r.frames = clip.frames();
          r.fps = clip.fps();
          r.values = clip.channels();
          r.trial = stem;
          r.style = labels.count(stem) ? labels.at(stem) : "unknown";
        }
      } catch (const Error& e) {
        r.error = (e.file().empty() ? full + ": " : "") + e.what();
      } catch (const std::exception& e) {
        r.error = full + ": " + e.what();
      }
      const int d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(d, total);
      }
    }
  };
  std::vector<std::thread> pool;
  try {
    for (int t = 1; t < std::min(s.threads, std::max(total, 1)); ++t) pool.emplace_back(work);
  } catch (...) {  // no thread to start: the running ones finish the list with this one
  }
  work();
  for (std::thread& t : pool) t.join();

  IndexReport rep;
  rep.manifest =
      "path\tdataset\tsubject\ttrial\tstyle\tskeleton\tframes\tfps\tvalues_per_frame\tline_"
      "endings\tsha256\tbytes\tnotes\n";
  for (const Row& r : rows) {
    if (!r.error.empty()) {
      rep.skipped.push_back(r.error);
      continue;
    }
    const bool motion = r.frames >= 0;
    std::string fps;
    if (motion) text::append_number(fps, r.fps);
    const std::string ext = extension_of(r.path);
    (ext == "asf" ? rep.asf : ext == "amc" ? rep.amc : rep.bvh)++;
    rep.manifest += r.path + "\t" + r.dataset + "\t" + r.subject + "\t" + r.trial + "\t" + r.style + "\t" + r.skeleton +
                    "\t" + (motion ? std::to_string(r.frames) : "") + "\t" + fps + "\t" +
                    (motion ? std::to_string(r.values) : "") + "\t" + r.endings + "\t" + r.sha + "\t" +
                    std::to_string(r.bytes) + "\t" + r.notes + "\n";
  }
  return rep;
}

}  // namespace motiongen::data
