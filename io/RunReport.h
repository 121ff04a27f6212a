#pragma once
// The analyst's run history exported: CSV (one row per run), JSON (a `runs` array whose
// entries carry the keys `ghostlab eval --json` uses for a filter, plus `id`, `labels` and
// `params`, the parameter JSON `ghostlab filter --params` reads) and a Markdown report (the
// comparison table, the best run by AA, each run's parameters).
// Numbers in CSV and Markdown: percentages and SA/DA/AA/HA with 2 decimals, seconds with 3,
// points per second as an integer.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/analysis/RunHistory.h"

namespace ghostlab::io {

std::string runHistoryCsv(const RunHistory& history);
nlohmann::json runHistoryJson(const RunHistory& history);
/// `title` heads the report ("# <title>"); `session` names what the runs were on.
std::string runHistoryMarkdown(const RunHistory& history, const std::string& title, const std::string& session);

enum class RunReportFormat { Csv, Json, Markdown };
/// The format a file name asks for: .csv, .json, .md; throws std::invalid_argument naming
/// the file otherwise.
RunReportFormat runReportFormatOf(const std::filesystem::path& file);
/// Writes atomically in the format the extension asks for; throws std::runtime_error
/// naming the file on failure.
void writeRunReport(const std::filesystem::path& file, const RunHistory& history, const std::string& session);

}  // namespace ghostlab::io
