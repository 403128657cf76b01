// What the report's sections share: the jobs' JSON by name, number helpers,
// and the document pair they write (report.md/index.html and results.md).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "motiongen/eval/report.h"
#include "reproduce/report.h"

namespace motiongen::reproduce {

using nlohmann::json;

// The JSON each job wrote (its stdout file, or summary.json of its folder),
// read once; null for a job that is missing, failed or wrote no JSON.
class Results {
 public:
  explicit Results(const Plan& plan);
  json get(const std::string& name) const;

 private:
  std::map<std::string, json> parsed_;
};

double num(const json& j);
double at(const json& j, std::initializer_list<const char*> path);  // NaN where the path is missing
std::string pm(double mean, double sd, int decimals = 1);           // "m ± sd" or "-"
std::string rel(const std::string& dir, const std::string& path);

// The report and results.md, written side by side: headings, paragraphs and
// tables go to both; figures only to the report. In results.md each table is
// followed by the commands of the jobs it was made of and the commit.
class Document {
 public:
  Document(const ReportContext& ctx, const Plan& plan);
  void heading(const std::string& text, int level = 2);
  void paragraph(const std::string& text);
  void figure(const std::string& path, const std::string& caption);
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
             const std::string& caption, const std::vector<std::string>& jobs);

  // A job's command line as results.md quotes it (the output folder as DIR).
  std::string command_of(const std::string& job) const;

  eval::Report report;   // report.md, index.html
  eval::Report results;  // the body of results.md

 private:
  const ReportContext& ctx_;
  const Plan& plan_;
};

// The sections, in the report's order.
void nested_discriminator_section(Document& doc, const Results& res, const ReportContext& ctx);
void discriminator_section(Document& doc, const Results& res, const ReportContext& ctx);
void generator_section(Document& doc, const Results& res, const ReportContext& ctx);
void benchmark_section(Document& doc, const Results& res);

// results.md: the summary table of headline figures (with where each number
// comes from) followed by `body`.
std::string results_markdown(const ReportContext& ctx, const Plan& plan, const Results& res, const eval::Report& body);

}  // namespace motiongen::reproduce
