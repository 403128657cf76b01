// `fetch_cmu` against a local HTTP server on 127.0.0.1 that serves
// ../shared/mocap/cmu in the CMU site's layout (subjects/35/35_01.amc); no
// test touches the internet.
#include "motiongen/data/fetch.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "motiongen/mocap/amc.h"
#include "motiongen/mocap/asf.h"
#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/manifest.h"
#include "support/test_data.h"

namespace motiongen::data {
namespace {

namespace fs = std::filesystem;

class LocalCmu : public ::testing::Test {
 protected:
  void SetUp() override {
    MOTIONGEN_REQUIRE_DATA();  // the server serves the shared CMU files
    ASSERT_TRUE(server_.set_mount_point("/subjects", test::data_path("cmu")));
    port_ = server_.bind_to_any_port("127.0.0.1");
    ASSERT_GT(port_, 0);
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    // One folder per test: CTest runs them as parallel processes.
    dir_ = ::testing::TempDir() + "/fetched-" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
  }
  void TearDown() override {
    server_.stop();
    if (thread_.joinable()) thread_.join();  // not started when SetUp skipped
  }
  FetchSettings settings() const {
    FetchSettings s;
    s.base_url = "http://127.0.0.1:" + std::to_string(port_);
    s.to = dir_;
    return s;
  }
  httplib::Server server_;
  std::thread thread_;
  int port_ = 0;
  std::string dir_;
};

TEST_F(LocalCmu, ProbesTrialsChecksFilesAndWritesAManifest) {
  FetchSettings s = settings();
  s.subjects = {"35"};
  s.index = test::data_path("cmu/INDEX-descriptions.tsv");
  const FetchReport r = fetch_cmu(s);
  // 35.asf and 35_01 .. 35_11 (35_12 is the first missing trial: probing stops).
  EXPECT_EQ(r.downloaded, 12);
  EXPECT_TRUE(r.missing.empty()) << r.missing[0];
  const Manifest m = load_manifest(dir_ + "/MANIFEST.tsv");
  ASSERT_EQ(m.rows.size(), 12u);
  const ManifestRow* row = m.find("35/35_01.amc");
  ASSERT_NE(row, nullptr);
  EXPECT_EQ(row->frames, 358);
  EXPECT_EQ(row->style, "walk");  // the index description
  EXPECT_EQ(row->skeleton, "35/35.asf");
  // The same bytes as the shared copy (sha256 column of both manifests).
  const ManifestRow* shared = test::manifest().find("cmu/35/35_01.amc");
  ASSERT_NE(shared, nullptr);
  const auto sha_of = [](const std::string& manifest, const std::string& path) {
    const std::string text = read_file(manifest);
    const std::size_t at = text.find("\n" + path + "\t");
    std::string line = text.substr(at + 1, text.find('\n', at + 1) - at - 1);
    std::vector<std::string> cells;
    std::size_t p = 0, q;
    while ((q = line.find('\t', p)) != std::string::npos) {
      cells.push_back(line.substr(p, q - p));
      p = q + 1;
    }
    return cells.at(10);
  };
  EXPECT_EQ(sha_of(dir_ + "/MANIFEST.tsv", "35/35_01.amc"),
            sha_of(test::data_path("MANIFEST.tsv"), "cmu/35/35_01.amc"));
  // A rerun fetches nothing again.
  const FetchReport again = fetch_cmu(s);
  EXPECT_EQ(again.downloaded, 0);
  EXPECT_EQ(again.already_present, 12);
}

TEST_F(LocalCmu, MissingFilesAreNamedAndTheRestStillFetched) {
  FetchSettings s = settings();
  s.trials = {"09_01", "35_02", "35_99"};
  const FetchReport r = fetch_cmu(s);
  // 09 has no ASF of its own on the server: named; its AMC is checked with 35's ASF.
  ASSERT_EQ(r.missing.size(), 2u);
  EXPECT_NE(r.missing[0].find("subjects/09/09.asf (HTTP 404)"), std::string::npos) << r.missing[0];
  EXPECT_NE(r.missing[1].find("subjects/35/35_99.amc (HTTP 404)"), std::string::npos) << r.missing[1];
  EXPECT_TRUE(fs::exists(dir_ + "/35/35_02.amc"));
  EXPECT_TRUE(fs::exists(dir_ + "/09/09_01.amc"));
  const Manifest m = load_manifest(dir_ + "/MANIFEST.tsv");
  const ManifestRow* row = m.find("09/09_01.amc");
  ASSERT_NE(row, nullptr);
  EXPECT_EQ(row->skeleton, "35/35.asf");
  EXPECT_EQ(row->style, "unknown");
  // Both listed files load with the manifest's skeleton.
  EXPECT_EQ(load_amc(dir_ + "/09/09_01.amc", load_asf(dir_ + "/35/35.asf")).frames(), *row->frames);
}

TEST_F(LocalCmu, ResumeRemovesTemporariesAndRefetchesBrokenFiles) {
  FetchSettings s = settings();
  s.trials = {"35_01"};
  fetch_cmu(s);
  // A killed run leaves at most a temporary; a damaged file is fetched again.
  write_file_atomic(dir_ + "/35/35_01.amc.tmp-motiongen-123", "half");
  write_file_atomic(dir_ + "/35/35_01.amc", "1\nroot 1 2\n");
  const FetchReport r = fetch_cmu(s);
  EXPECT_EQ(r.downloaded, 1);
  EXPECT_EQ(r.already_present, 1);  // the ASF
  EXPECT_FALSE(fs::exists(dir_ + "/35/35_01.amc.tmp-motiongen-123"));
  EXPECT_EQ(load_amc(dir_ + "/35/35_01.amc", load_asf(dir_ + "/35/35.asf")).frames(), 358);
}

// A trial list: its trials are fetched as listed (no probing), labelled with
// its styles; lines starting with # are comments.
TEST_F(LocalCmu, ATrialListIsFetchedAndLabelsItsTrials) {
  const std::string list = dir_ + "-list.tsv";
  write_file_atomic(list, "# trial\tstyle\n35_03\twalk\n35_02\tslow walk\n");
  FetchSettings s = settings();
  s.list = list;
  const FetchReport r = fetch_cmu(s);
  EXPECT_EQ(r.downloaded, 3);  // 35.asf, 35_03, 35_02
  EXPECT_TRUE(r.missing.empty());
  const Manifest m = load_manifest(dir_ + "/MANIFEST.tsv");
  EXPECT_EQ(m.rows.size(), 3u);
  ASSERT_NE(m.find("35/35_02.amc"), nullptr);
  EXPECT_EQ(m.find("35/35_02.amc")->style, "slow walk");
  EXPECT_EQ(m.find("35/35_03.amc")->style, "walk");
  EXPECT_EQ(m.find("35/35_01.amc"), nullptr);
  EXPECT_FALSE(fs::exists(dir_ + "/35/35_01.amc"));
}

TEST(Fetch, ATrialListNamesTheFileAndLineOfABadTrial) {
  const std::string dir = ::testing::TempDir() + "/fetch-bad-list";
  fs::create_directories(dir);
  const std::string list = dir + "/list.tsv";
  write_file_atomic(list, "# trial\tstyle\n35_01\twalk\n3502\twalk\n");
  FetchSettings s;
  s.base_url = "http://127.0.0.1:9";  // never reached: the list is read first
  s.to = dir + "/out";
  s.list = list;
  try {
    fetch_cmu(s);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), list);
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.reason(), "trial '3502' is not SUBJECT_NN (e.g. 35_01)");
  }
}

TEST(Fetch, SettingsAreChecked) {
  FetchSettings s;
  EXPECT_THROW(s.validate(), Error);
  s.to = "x";
  EXPECT_THROW(s.validate(), Error);
  s.trials = {"3501"};
  EXPECT_THROW(s.validate(), Error);
  s.trials = {"35_01"};
  s.base_url = "ftp://x";
  EXPECT_THROW(s.validate(), Error);
}

TEST(Fetch, AnUnreachableServerIsOneErrorAndWritesNoManifest) {
  FetchSettings s;
  s.base_url = "http://127.0.0.1:9";  // discard port: nothing listens
  s.to = ::testing::TempDir() + "/fetch-unreachable";
  s.trials = {"35_01", "09_01"};
  try {
    fetch_cmu(s);
    FAIL() << "no error for an unreachable site";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot reach http://127.0.0.1:9"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(s.to + "/MANIFEST.tsv"));
}

TEST(Fetch, ASiteThatGoesAwayKeepsTheRowsOfWhatIsThere) {
  MOTIONGEN_REQUIRE_DATA();
  FetchSettings s;
  s.base_url = "http://127.0.0.1:9";  // discard port: nothing listens
  s.to = ::testing::TempDir() + "/fetch-gone";
  std::filesystem::remove_all(s.to);
  std::filesystem::create_directories(s.to + "/35");
  for (const char* f : {"35/35.asf", "35/35_01.amc"})
    std::filesystem::copy_file(test::data_path(std::string("cmu/") + f), s.to + "/" + f);
  s.trials = {"35_01", "35_02"};
  try {
    fetch_cmu(s);
    FAIL() << "no error for an unreachable site";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot reach http://127.0.0.1:9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("the files fetched so far are in"), std::string::npos) << e.what();
  }
  const Manifest m = load_manifest(s.to + "/MANIFEST.tsv");
  ASSERT_EQ(m.rows.size(), 2u);
  EXPECT_EQ(m.rows[0].path, "35/35.asf");
  EXPECT_EQ(m.rows[1].path, "35/35_01.amc");
}

}  // namespace
}  // namespace motiongen::data
