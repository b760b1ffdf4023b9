#include "report/markdown_html.h"

#include <sstream>
#include <vector>

namespace ppcbed {

std::string EscapeHtml(const std::string& text) {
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

namespace {

// **bold**, `code` and \| inside one line of text (escaped first).
std::string Inline(const std::string& raw) {
  std::string text;
  for (size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] == '\\' && i + 1 < raw.size() && raw[i + 1] == '|') continue;  // "\|" is a literal |
    text += raw[i];
  }
  text = EscapeHtml(text);
  std::string out;
  bool bold = false, code = false;
  for (size_t i = 0; i < text.size(); ++i) {
    if (!code && text.compare(i, 2, "**") == 0) {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      ++i;
    } else if (text[i] == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else {
      out += text[i];
    }
  }
  if (code) out += "</code>";
  if (bold) out += "</strong>";
  return out;
}

// The cells of "| a | b \| c |": split on unescaped pipes.
std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += "\\|";
      ++i;
    } else if (line[i] == '|') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  for (auto& c : cells) {
    const size_t a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
    c = a == std::string::npos ? "" : c.substr(a, b - a + 1);
  }
  return cells;
}

std::string Table(const std::vector<std::string>& lines) {
  std::string out = "<div class=\"table\"><table>\n<thead><tr>";
  for (const auto& c : Cells(lines[0])) out += "<th>" + Inline(c) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (size_t i = 2; i < lines.size(); ++i) {
    out += "<tr>";
    for (const auto& c : Cells(lines[i])) out += "<td>" + Inline(c) + "</td>";
    out += "</tr>\n";
  }
  return out + "</tbody></table></div>\n";
}

}  // namespace

std::string MarkdownToHtml(const std::string& markdown) {
  std::istringstream in(markdown);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string out, paragraph;
  auto end_paragraph = [&] {
    if (!paragraph.empty()) out += "<p>" + Inline(paragraph) + "</p>\n";
    paragraph.clear();
  };
  for (size_t i = 0; i < lines.size();) {
    const std::string& line = lines[i];
    if (line.empty()) {
      end_paragraph();
      ++i;
    } else if (line[0] == '#') {
      end_paragraph();
      const size_t level = line.find_first_not_of('#');
      const std::string tag = std::string("h").append(std::to_string(std::min<size_t>(level, 4)));
      out.append("<").append(tag).append(">").append(Inline(line.substr(line.find_first_not_of(' ', level))));
      out.append("</").append(tag).append(">\n");
      ++i;
    } else if (line[0] == '|') {
      end_paragraph();
      std::vector<std::string> table;
      while (i < lines.size() && !lines[i].empty() && lines[i][0] == '|') table.push_back(lines[i++]);
      out += Table(table);
    } else if (line.rfind("- ", 0) == 0) {
      end_paragraph();
      out += "<ul>\n";
      while (i < lines.size() && lines[i].rfind("- ", 0) == 0) {
        std::string item = lines[i++].substr(2);
        // Continuation lines of an item are indented.
        while (i < lines.size() && lines[i].rfind("  ", 0) == 0) item.append(" ").append(lines[i++].substr(2));
        out += "<li>" + Inline(item) + "</li>\n";
      }
      out += "</ul>\n";
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + line;
      ++i;
    }
  }
  end_paragraph();
  return out;
}

}  // namespace ppcbed
