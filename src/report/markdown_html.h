// The markdown ppcbed writes (compare.md, league.md, paper.md, table) as HTML, for the reports:
// headings (#, ##, ###), pipe tables (the row after the header is the separator), bullet lists
// ("- "), paragraphs, **bold**, `code` and backslash-escaped pipes. Not a general markdown
// parser: only what ppcbed's own writers produce.
#pragma once

#include <string>

namespace ppcbed {

// Escapes &, <, > and " for HTML text and attributes.
std::string EscapeHtml(const std::string& text);

std::string MarkdownToHtml(const std::string& markdown);

}  // namespace ppcbed
