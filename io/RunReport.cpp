#include "io/RunReport.h"

#include <cstdio>
#include <stdexcept>

#include "io/AtomicFile.h"
#include "io/EvaluationJson.h"
#include "io/FilterParamsWriter.h"

namespace ghostlab::io {

using json = nlohmann::json;

namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string pct(double v) { return fixed(v, 2); }

std::string paramsText(const RunRecord& r) { return r.params ? filterParamsToJson(*r.params).dump() : "{}"; }

std::string csvQuoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string runHistoryCsv(const RunHistory& history) {
  std::string out =
      "run,filter,labels,points,removed,ghosts,ghosts_removed,others,other_removed,ghosts_removed_pct,"
      "other_removed_pct,plane_error_improvement_pct,plane_inlier_improvement_pct,sa,da,aa,ha,filtered_pct,"
      "seconds,points_per_second,params\n";
  for (const RunRecord& r : history.runs()) {
    const GhostCounts& c = r.eval.counts;
    out += std::to_string(r.id) + "," + csvQuoted(r.filter) + "," + csvQuoted(r.labels) + "," +
           std::to_string(c.points) + "," + std::to_string(c.removed) + "," + std::to_string(c.ghosts) + "," +
           std::to_string(c.ghostsRemoved) + "," + std::to_string(c.others) + "," + std::to_string(c.othersRemoved) +
           "," + pct(c.ghostsRemovedPct()) + "," + pct(c.otherRemovedPct()) + "," +
           pct(r.eval.planeErrorImprovementPct) + "," + pct(r.eval.planeInlierImprovementPct) + "," + pct(c.sa()) +
           "," + pct(c.da()) + "," + pct(c.aa()) + "," + pct(c.ha()) + "," + pct(c.filteredPct()) + "," +
           fixed(r.eval.seconds, 3) + "," + fixed(r.eval.pointsPerSecond, 0) + "," + csvQuoted(paramsText(r)) + "\n";
  }
  return out;
}

json runHistoryJson(const RunHistory& history) {
  json j;
  j["runs"] = json::array();
  for (const RunRecord& r : history.runs()) {
    json run = evaluationJson(r.eval);
    run["id"] = r.id;
    run["name"] = r.filter;
    run["labels"] = r.labels;
    run["params"] = r.params ? filterParamsToJson(*r.params) : json::object();
    j["runs"].push_back(std::move(run));
  }
  const RunRecord* best = history.bestByAa();
  j["best_by_aa"] = best ? json(best->id) : json(nullptr);
  return j;
}

std::string runHistoryMarkdown(const RunHistory& history, const std::string& title, const std::string& session) {
  std::string out = "# " + title + "\n\n";
  out += "Session: " + session + ". " + std::to_string(history.size()) + (history.size() == 1 ? " run" : " runs") +
         ".\n\n";
  out +=
      "| Run | Filter | Labels | Ghosts removed % | Other removed % | Plane error improvement % | "
      "Plane inlier improvement % | SA | DA | AA | HA | Filtered % | Seconds |\n";
  out += "|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const RunRecord& r : history.runs()) {
    const GhostCounts& c = r.eval.counts;
    out += "| " + std::to_string(r.id) + " | " + r.filter + " | " + r.labels + " | " + pct(c.ghostsRemovedPct()) +
           " | " + pct(c.otherRemovedPct()) + " | " + pct(r.eval.planeErrorImprovementPct) + " | " +
           pct(r.eval.planeInlierImprovementPct) + " | " + pct(c.sa()) + " | " + pct(c.da()) + " | " + pct(c.aa()) +
           " | " + pct(c.ha()) + " | " + pct(c.filteredPct()) + " | " + fixed(r.eval.seconds, 3) + " |\n";
  }
  if (const RunRecord* best = history.bestByAa())
    out += "\nBest by AA: run " + std::to_string(best->id) + " (" + best->filter + "), AA " +
           pct(best->eval.counts.aa()) + ".\n";
  if (!history.empty()) out += "\n## Parameters\n";
  for (const RunRecord& r : history.runs()) {
    out += "\nRun " + std::to_string(r.id) + " (" + r.filter + "):\n\n```json\n" +
           (r.params ? filterParamsToJson(*r.params).dump(2) : std::string("{}")) + "\n```\n";
  }
  return out;
}

RunReportFormat runReportFormatOf(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".csv") return RunReportFormat::Csv;
  if (ext == ".json") return RunReportFormat::Json;
  if (ext == ".md") return RunReportFormat::Markdown;
  throw std::invalid_argument(file.string() + ": a run report is .csv, .json or .md (got '" + ext + "')");
}

void writeRunReport(const std::filesystem::path& file, const RunHistory& history, const std::string& session) {
  std::string text;
  switch (runReportFormatOf(file)) {
    case RunReportFormat::Csv: text = runHistoryCsv(history); break;
    case RunReportFormat::Json: text = runHistoryJson(history).dump(2) + "\n"; break;
    case RunReportFormat::Markdown: text = runHistoryMarkdown(history, "GhostLab run report", session); break;
  }
  writeFileAtomically(file, text);
}

}  // namespace ghostlab::io
