#include "reports/table.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.h"
#include "core/text.h"

namespace reports {
namespace {

// Display width of UTF-8 text: code points (every character this project prints is narrow).
std::size_t Width(std::string_view text) {
  return static_cast<std::size_t>(std::count_if(
      text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

std::string Pad(const std::string& text, std::size_t width, bool left) {
  const std::size_t w = Width(text);
  if (w >= width) return text;
  const std::string fill(width - w, ' ');
  return left ? text + fill : fill + text;
}

std::string MarkdownCell(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::vector<std::string> FormatNames() { return {"text", "markdown", "csv", "latex", "html", "json"}; }

std::string_view FormatName(Format format) {
  switch (format) {
    case Format::kText: return "text";
    case Format::kMarkdown: return "markdown";
    case Format::kCsv: return "csv";
    case Format::kLatex: return "latex";
    case Format::kHtml: return "html";
    case Format::kJson: return "json";
  }
  return "text";
}

Format ParseFormat(std::string_view name) {
  const auto names = FormatNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<Format>(i);
  }
  throw core::UsageError("--format `{}` is not a report format; accepted: {}{}", name,
                         core::Join(names, ", "), core::DidYouMean(name, names));
}

std::string RenderText(const std::vector<Table>& tables) {
  std::string out;
  for (std::size_t t = 0; t < tables.size(); ++t) {
    const Table& table = tables[t];
    if (t > 0) out += "\n";
    if (!table.title.empty()) out += table.title + "\n\n";
    std::vector<std::size_t> widths(table.header.size(), 0);
    const auto measure = [&](const std::vector<std::string>& row) {
      for (std::size_t c = 0; c < row.size() && c < widths.size(); ++c)
        widths[c] = std::max(widths[c], Width(row[c]));
    };
    measure(table.header);
    for (const auto& row : table.rows) measure(row);
    const auto line = [&](const std::vector<std::string>& row) {
      std::string text;
      for (std::size_t c = 0; c < widths.size(); ++c) {
        if (c > 0) text += "  ";
        const std::string cell = c < row.size() ? row[c] : "";
        text += Pad(cell, widths[c], static_cast<int>(c) < table.left_columns);
      }
      while (!text.empty() && text.back() == ' ') text.pop_back();
      return text + "\n";
    };
    out += line(table.header);
    std::size_t total = 0;
    for (std::size_t c = 0; c < widths.size(); ++c) total += widths[c] + (c > 0 ? 2 : 0);
    out += std::string(total, '-') + "\n";
    for (const auto& row : table.rows) out += line(row);
    if (!table.notes.empty()) out += "\n";
    for (const auto& note : table.notes) out += note + "\n";
  }
  return out;
}

std::string RenderMarkdown(const std::vector<Table>& tables) {
  std::string out;
  for (std::size_t t = 0; t < tables.size(); ++t) {
    const Table& table = tables[t];
    if (t > 0) out += "\n";
    if (!table.title.empty()) out += "### " + table.title + "\n\n";
    const auto line = [&](const std::vector<std::string>& row) {
      std::string text = "|";
      for (std::size_t c = 0; c < table.header.size(); ++c)
      {
        text += ' ';
        text += MarkdownCell(c < row.size() ? row[c] : "");
        text += " |";
      }
      return text + "\n";
    };
    out += line(table.header);
    out += "|";
    for (std::size_t c = 0; c < table.header.size(); ++c)
      out += static_cast<int>(c) < table.left_columns ? " :--- |" : " ---: |";
    out += "\n";
    for (const auto& row : table.rows) out += line(row);
    if (!table.notes.empty()) out += "\n";
    for (const auto& note : table.notes) out += MarkdownCell(note) + "\n\n";
  }
  return out;
}

std::string LatexEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "\\&"; break;
      case '%': out += "\\%"; break;
      case '$': out += "\\$"; break;
      case '#': out += "\\#"; break;
      case '_': out += "\\_"; break;
      case '{': out += "\\{"; break;
      case '}': out += "\\}"; break;
      case '~': out += "\\textasciitilde{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '\\': out += "\\textbackslash{}"; break;
      default: out += c;
    }
  }
  return out;
}

std::string RenderLatex(const std::vector<Table>& tables) {
  std::string out = "% needs \\usepackage{booktabs}\n";
  for (const Table& table : tables) {
    out += "\\begin{table}\n\\centering\n";
    if (!table.title.empty()) out += "\\caption{" + LatexEscape(table.title) + "}\n";
    std::string spec;
    for (std::size_t c = 0; c < table.header.size(); ++c)
      spec += static_cast<int>(c) < table.left_columns ? 'l' : 'r';
    out += "\\begin{tabular}{" + spec + "}\n\\toprule\n";
    const auto line = [&](const std::vector<std::string>& row) {
      std::vector<std::string> cells;
      for (std::size_t c = 0; c < table.header.size(); ++c)
        cells.push_back(LatexEscape(c < row.size() ? row[c] : ""));
      return core::Join(cells, " & ") + " \\\\\n";
    };
    out += line(table.header);
    out += "\\midrule\n";
    for (const auto& row : table.rows) out += line(row);
    out += "\\bottomrule\n\\end{tabular}\n";
    if (!table.notes.empty()) {
      out += "\\par\\footnotesize\n";
      for (const auto& note : table.notes) out += LatexEscape(note) + "\\par\n";
    }
    out += "\\end{table}\n";
  }
  return out;
}

std::string HtmlEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string RenderHtml(const std::vector<Table>& tables, const std::string& page_title) {
  std::string out =
      "<!DOCTYPE html>\n<html>\n<head>\n<meta charset=\"utf-8\">\n<title>" +
      HtmlEscape(page_title) +
      "</title>\n<style>table{border-collapse:collapse}th,td{padding:2px 8px;border-bottom:1px "
      "solid #ccc}td.n{text-align:right}</style>\n</head>\n<body>\n";
  for (const Table& table : tables) {
    if (!table.title.empty()) out += "<h2>" + HtmlEscape(table.title) + "</h2>\n";
    out += "<table>\n<thead><tr>";
    for (const auto& h : table.header) out += "<th>" + HtmlEscape(h) + "</th>";
    out += "</tr></thead>\n<tbody>\n";
    for (const auto& row : table.rows) {
      out += "<tr>";
      for (std::size_t c = 0; c < table.header.size(); ++c) {
        out += static_cast<int>(c) < table.left_columns ? "<td>" : "<td class=\"n\">";
        out += HtmlEscape(c < row.size() ? row[c] : "") + "</td>";
      }
      out += "</tr>\n";
    }
    out += "</tbody>\n</table>\n";
    for (const auto& note : table.notes) out += "<p>" + HtmlEscape(note) + "</p>\n";
  }
  out += "</body>\n</html>\n";
  return out;
}

std::string CsvField(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string RenderCsv(const Table& table) {
  const auto line = [](const std::vector<std::string>& row) {
    std::vector<std::string> cells;
    for (const auto& cell : row) cells.push_back(CsvField(cell));
    return core::Join(cells, ",") + "\n";
  };
  std::string out = line(table.header);
  for (const auto& row : table.rows) out += line(row);
  return out;
}

std::string Render(Format format, const std::vector<Table>& tables, const std::string& page_title) {
  switch (format) {
    case Format::kText: return RenderText(tables);
    case Format::kMarkdown: return RenderMarkdown(tables);
    case Format::kLatex: return RenderLatex(tables);
    case Format::kHtml: return RenderHtml(tables, page_title);
    case Format::kCsv:
    case Format::kJson: break;
  }
  HOLOWALK_CHECK(false, "Render() called for {}", FormatName(format));
  return {};
}

}  // namespace reports
