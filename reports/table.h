#pragma once
// Plain tables and their renderings in the formats papers and scripts use: aligned text,
// Markdown, CSV (RFC 4180 quoting), LaTeX (booktabs) and HTML. JSON is built by each report
// from its numbers, not from the display strings.

#include <string>
#include <string_view>
#include <vector>

namespace reports {

enum class Format { kText, kMarkdown, kCsv, kLatex, kHtml, kJson };

/// Accepted names, in order: text, markdown, csv, latex, html, json.
std::vector<std::string> FormatNames();
std::string_view FormatName(Format format);
/// A usage error names the value, the accepted names and the closest one.
Format ParseFormat(std::string_view name);

struct Table {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;  ///< lines printed under the table
  int left_columns = 1;            ///< columns aligned left in text; the rest align right
};

std::string RenderText(const std::vector<Table>& tables);
std::string RenderMarkdown(const std::vector<Table>& tables);
std::string RenderLatex(const std::vector<Table>& tables);
/// A whole HTML page with one <table> per table.
std::string RenderHtml(const std::vector<Table>& tables, const std::string& page_title);
/// Header and rows only (no title, no notes).
std::string RenderCsv(const Table& table);
/// Any of the display formats (not kCsv or kJson).
std::string Render(Format format, const std::vector<Table>& tables, const std::string& page_title);

std::string CsvField(std::string_view text);
std::string LatexEscape(std::string_view text);
std::string HtmlEscape(std::string_view text);

}  // namespace reports
