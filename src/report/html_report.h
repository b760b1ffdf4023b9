// report.html beside a result (`run`, `compare`, `sweep`, `paper`, `league`): one
// self-contained page that opens offline — the tables, every figure as inline SVG, the video
// as a data URI, the resolved scenarios — with no network and no external script or style,
// laid out for a phone as for a desktop. A short inline script checks on load that every
// figure has a size and every video decoded, marks the page (<html data-media="ok"> or
// "failed: …") and shows a warning on the page when something did not load.
#pragma once

#include <string>
#include <vector>

namespace ppcbed {

class HtmlReport {
 public:
  // `title`: plain text (the page's <title> and heading); `what`: the command that made it.
  HtmlReport(std::string title, std::string what);

  void Markdown(const std::string& markdown);  // ppcbed's own markdown (markdown_html.h)
  void Heading(const std::string& text);
  // The SVG file inline, with a caption (plain text). Throws InputError naming a missing file.
  void Figure(const std::string& svg_path, const std::string& caption);
  // The MP4 file as a data URI in a <video> with controls. Throws InputError if missing.
  void Video(const std::string& mp4_path, const std::string& caption);
  // A text file (a resolved scenario, a summary) folded under `summary`.
  void TextFile(const std::string& summary, const std::string& path);

  // Writes the page through a partial file. Throws IoError naming the path.
  void Write(const std::string& path) const;

 private:
  std::string title_, what_, body_;
  int figures_ = 0;  // numbers each inline SVG's ids
};

// RFC 4648 base64 (for data URIs).
std::string Base64(const std::string& bytes);

}  // namespace ppcbed
