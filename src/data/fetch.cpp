#include "motiongen/data/fetch.h"

#include <httplib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "data/file_facts.h"
#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/text.h"

namespace motiongen::data {

namespace fs = std::filesystem;

void FetchSettings::validate() const {
  if (to.empty()) throw Error("fetch needs a destination folder (--to DIR)");
  if (subjects.empty() && trials.empty() && list.empty()) throw Error("fetch needs subjects, trials or a trial list");
  for (const std::string& t : trials)
    if (t.find('_') == std::string::npos) throw Error("trial '" + t + "' is not SUBJECT_NN (e.g. 35_01)");
  if (base_url.rfind("http://", 0) != 0 && base_url.rfind("https://", 0) != 0)
    throw Error("the base URL must start with http:// or https://, not '" + base_url + "'");
}

namespace {

std::string two_digits(int k) {
  const std::string n = std::to_string(k);
  return n.size() < 2 ? "0" + n : n;
}

struct Remote {
  std::unique_ptr<httplib::Client> client;
  std::string prefix;  // path part of the base URL
  std::string site;    // scheme, host and port
  // Set at the first request that could not connect; later requests are not
  // tried (a site that is down would cost a timeout per file).
  std::string unreachable;
  explicit Remote(const std::string& base) {
    const std::size_t scheme_end = base.find("://") + 3;
    const std::size_t slash = base.find('/', scheme_end);
    const std::string host = base.substr(0, slash);
    prefix = slash == std::string::npos ? "" : base.substr(slash);
    while (!prefix.empty() && prefix.back() == '/') prefix.pop_back();
    client = std::make_unique<httplib::Client>(host);
    site = host;
    client->set_connection_timeout(10);
    client->set_read_timeout(60);
    client->set_follow_location(true);
  }
  // Body on HTTP 200; otherwise sets `why` and returns false.
  bool get(const std::string& path, std::string& body, std::string& why) {
    if (!unreachable.empty()) {
      why = "not asked: " + unreachable;
      return false;
    }
    auto res = client->Get((prefix + "/" + path).c_str());
    if (!res && (res.error() == httplib::Error::Connection || res.error() == httplib::Error::ConnectionTimeout)) {
      unreachable = "cannot reach " + site + " (" + httplib::to_string(res.error()) + "; no network?)";
      why = unreachable;
      return false;
    }
    if (!res) {
      why = "no answer (" + httplib::to_string(res.error()) + ")";
      return false;
    }
    if (res->status != 200) {
      why = "HTTP " + std::to_string(res->status);
      return false;
    }
    body = std::move(res->body);
    return true;
  }
};

struct Entry {
  std::string path;  // relative to DIR
  std::string subject, trial, skeleton, description;
  long long frames = -1;
  int values = 0;
  std::string endings, sha, remote;
  std::size_t bytes = 0;
};

}  // namespace

FetchReport fetch_cmu(const FetchSettings& s, const std::function<void(const std::string&)>& log) {
  s.validate();
  auto say = [&](const std::string& m) {
    if (log) log(m);
  };
  fs::create_directories(s.to);
  // Temporaries of an interrupted run are removed: files only ever appear whole.
  for (const auto& e : fs::recursive_directory_iterator(s.to))
    if (e.is_regular_file() && e.path().filename().string().find(".tmp-motiongen-") != std::string::npos)
      fs::remove(e.path());
  std::map<std::string, std::string> descriptions;
  std::vector<std::string> trials_wanted = s.trials;
  auto read_labels = [&](const std::string& path, bool add_trials) {
    const std::string text = read_file(path);
    text::LineReader r(text);
    std::string_view line;
    while (r.next(line)) {
      const std::size_t tab = line.find('\t');
      if (tab == std::string_view::npos || line.front() == '#') continue;
      const std::string trial(line.substr(0, tab));
      if (add_trials && trial.find('_') == std::string::npos)
        throw Error("trial '" + trial + "' is not SUBJECT_NN (e.g. 35_01)", path, r.line_number());
      descriptions[trial] = std::string(text::trim(line.substr(tab + 1)));
      if (add_trials && std::find(trials_wanted.begin(), trials_wanted.end(), trial) == trials_wanted.end())
        trials_wanted.push_back(trial);
    }
  };
  if (!s.index.empty()) read_labels(s.index, false);
  if (!s.list.empty()) read_labels(s.list, true);
  std::vector<std::string> subjects = s.subjects;
  std::map<std::string, std::vector<std::string>> listed;
  for (const std::string& t : trials_wanted) {
    const std::string subj = t.substr(0, t.find('_'));
    if (std::find(subjects.begin(), subjects.end(), subj) == subjects.end()) subjects.push_back(subj);
    listed[subj].push_back(t);
  }
  Remote remote(s.base_url);
  FetchReport rep;
  std::vector<Entry> entries;
  std::shared_ptr<const Skeleton> any_skeleton;
  std::string any_skeleton_path;

  // Fetches (or finds) one file, checked by `check` before it is renamed in.
  auto obtain = [&](const std::string& rel, const std::string& remote_path,
                    const std::function<void(const std::string&)>& check, std::string& data) -> bool {
    const std::string local = s.to + "/" + rel;
    if (fs::exists(local)) {
      try {
        data = read_file(local);
        check(data);
        ++rep.already_present;
        return true;
      } catch (const Error&) {
        say("re-fetching " + rel + " (the local copy does not parse)");
      }
    }
    std::string why;
    if (!remote.get(remote_path, data, why)) {
      rep.missing.push_back(remote_path + " (" + why + ")");
      return false;
    }
    try {
      check(data);
    } catch (const Error& e) {
      rep.missing.push_back(remote_path + " (does not parse: " + e.reason() + ")");
      return false;
    }
    fs::create_directories(fs::path(local).parent_path());
    write_file_atomic(local, data);
    ++rep.downloaded;
    say("fetched " + rel);
    return true;
  };

  // Every subject's ASF first, so a subject without one can borrow another's.
  std::map<std::string, std::shared_ptr<const Skeleton>> skeleton_of;
  for (const std::string& subj : subjects) {
    std::shared_ptr<const Skeleton> sk;
    std::string data;
    const std::string asf_rel = subj + "/" + subj + ".asf";
    if (obtain(
            asf_rel, "subjects/" + subj + "/" + subj + ".asf", [&](const std::string& d) { sk = parse_asf(d); },
            data)) {
      Entry e;
      e.path = asf_rel;
      e.subject = subj;
      e.description = "skeleton (ASF)";
      e.endings = line_endings(data);
      e.sha = sha256_hex(data);
      e.bytes = data.size();
      e.remote = "subjects/" + asf_rel;
      entries.push_back(e);
      if (!any_skeleton) {
        any_skeleton = sk;
        any_skeleton_path = asf_rel;
      }
    }
    skeleton_of[subj] = sk;
  }
  for (const std::string& subj : subjects) {
    std::string data;
    const std::string asf_rel = subj + "/" + subj + ".asf";
    const std::shared_ptr<const Skeleton> sk = skeleton_of[subj];
    const std::shared_ptr<const Skeleton> use = sk ? sk : any_skeleton;
    const std::string use_path = sk ? asf_rel : any_skeleton_path;
    std::vector<std::string> trials = listed[subj];
    const bool probe = trials.empty();
    for (int k = 1; probe ? k <= s.probe_limit : k <= static_cast<int>(trials.size()); ++k) {
      const std::string trial = probe ? subj + "_" + two_digits(k) : trials[static_cast<std::size_t>(k - 1)];
      const std::string rel = subj + "/" + trial + ".amc";
      if (!use) {
        rep.missing.push_back("subjects/" + rel + " (not fetched: no ASF to check it with)");
        if (probe) break;
        continue;
      }
      long long frames = 0;
      const std::size_t before = rep.missing.size();
      const bool ok = obtain(
          rel, "subjects/" + rel, [&](const std::string& d) { frames = parse_amc(d, use).frames(); }, data);
      if (!ok) {
        // Probing ends at the first missing trial; that one is not an error.
        if (probe && rep.missing.size() > before && rep.missing.back().find("HTTP 404") != std::string::npos)
          rep.missing.pop_back();
        if (probe) break;
        continue;
      }
      Entry e;
      e.path = rel;
      e.subject = subj;
      e.trial = trial.substr(trial.find('_') + 1);
      e.skeleton = use_path;
      const auto d = descriptions.find(trial);
      e.description = d == descriptions.end() ? "unknown" : d->second;
      e.frames = frames;
      e.values = use->channel_count();
      e.endings = line_endings(data);
      e.sha = sha256_hex(data);
      e.bytes = data.size();
      e.remote = "subjects/" + rel;
      entries.push_back(e);
    }
  }
  // Rows of an earlier run's manifest stay, for files not fetched this time.
  std::vector<std::string> kept;
  const std::string manifest_path = s.to + "/MANIFEST.tsv";
  if (fs::exists(manifest_path)) {
    const std::string old = read_file(manifest_path);
    text::LineReader r(old);
    std::string_view line;
    bool header = true;
    while (r.next(line)) {
      if (header || line.empty()) {
        header = false;
        continue;
      }
      const std::string path(line.substr(0, line.find('\t')));
      const bool again = std::any_of(entries.begin(), entries.end(), [&](const Entry& e) { return e.path == path; });
      if (!again && fs::exists(s.to + "/" + path)) kept.emplace_back(line);
    }
  }
  // An unreachable site: the files fetched before it went away keep their rows
  // (when there are any), and the run fails with one line.
  if (!remote.unreachable.empty() && entries.empty() && kept.empty()) throw Error(remote.unreachable);
  std::string manifest =
      "path\tdataset\tsubject\ttrial\tstyle\tskeleton\tframes\tfps\tvalues_per_frame\tline_endings\tsha256\tbytes\t"
      "source_repo\tsource_path\tsource_commit\tsource_description\tnotes\n";
  for (const Entry& e : entries) {
    const bool amc = e.frames >= 0;
    manifest +=
        e.path + "\tCMU\t" + e.subject + "\t" + e.trial + "\t" + (amc ? e.description : "skeleton (ASF)") + "\t" +
        e.skeleton + "\t" + (amc ? std::to_string(e.frames) : "") + "\t" + (amc ? "120" : "") + "\t" +
        (amc ? std::to_string(e.values) : "") + "\t" + e.endings + "\t" + e.sha + "\t" + std::to_string(e.bytes) +
        "\t" + s.base_url + "\t" + e.remote + "\t\t" + e.description + "\t" +
        (amc && e.skeleton != e.subject + "/" + e.subject + ".asf" ? "no ASF of its own; checked with " + e.skeleton
                                                                   : "") +
        "\n";
  }
  for (const std::string& k : kept) manifest += k + "\n";
  rep.manifest = manifest_path;
  rep.manifest_rows = static_cast<int>(entries.size() + kept.size());
  write_file_atomic(rep.manifest, manifest);
  if (!remote.unreachable.empty())
    throw Error(remote.unreachable + "; the files fetched so far are in " + rep.manifest);
  return rep;
}

}  // namespace motiongen::data
