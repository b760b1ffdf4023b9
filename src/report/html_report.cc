#include "report/html_report.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/input_error.h"
#include "base/output_file.h"
#include "report/markdown_html.h"

namespace ppcbed {
namespace fs = std::filesystem;

namespace {

std::string ReadWhole(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("report: cannot read the " + what + " '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const char* const kStyle = R"(
body{font-family:"DejaVu Sans",system-ui,sans-serif;margin:0 auto;padding:0 12px 40px;max-width:1100px;
color:#1f1f1f;line-height:1.45}
h1,h2,h3,h4,p,li,code{overflow-wrap:anywhere}h1{font-size:1.5em;margin:.8em 0 .2em}h2{font-size:1.2em;margin-top:1.6em;border-bottom:1px solid #ddd}
h3{font-size:1.05em}.what{color:#555;margin-top:0}code{background:#f3f3f3;padding:0 3px;border-radius:3px}
.table{overflow-x:auto}table{border-collapse:collapse;font-size:.9em;margin:.5em 0}
th,td{border:1px solid #ccc;padding:3px 7px;text-align:left;vertical-align:top}th{background:#f3f3f3}
figure{margin:1em 0}figure svg,video{max-width:100%;height:auto;display:block}
figcaption{font-size:.9em;color:#444;margin-top:.3em}pre{overflow-x:auto;background:#f7f7f7;padding:8px;font-size:.85em}
.warning{background:#fde2e1;border:1px solid #d33;padding:8px}
)";

// Marks the page once every figure has been measured and every video has loaded or failed.
const char* const kMediaCheck = R"(
(function(){
  var problems=[],pending=0;
  function finish(){
    if(pending>0)return;
    var root=document.documentElement;
    root.setAttribute('data-media',problems.length?'failed: '+problems.join('; '):'ok');
    if(problems.length){var p=document.createElement('p');p.className='warning';
      p.textContent='Not everything on this page loaded: '+problems.join('; ');document.body.prepend(p);}
  }
  window.addEventListener('load',function(){
    document.querySelectorAll('figure svg').forEach(function(s,i){
      var b=s.getBoundingClientRect();if(!(b.width>0&&b.height>0))problems.push('figure '+(i+1)+' has no size');});
    document.querySelectorAll('video').forEach(function(v,i){
      if(v.readyState>=1)return;pending++;
      v.addEventListener('loadedmetadata',function(){pending--;finish();});
      v.addEventListener('error',function(){problems.push('video '+(i+1)+' did not load');pending--;finish();});});
    finish();
  });
})();
)";

// Replaces every `from` in `text` by `to`.
std::string ReplaceAll(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// An SVG document without its XML declaration, sized by the page (viewBox kept). Its clip ids
// get the figure's number: in one HTML page every id is shared by all inline SVGs, and figure
// 2's url(#clip0) would otherwise clip to figure 1's rectangle.
std::string InlineSvg(const std::string& svg, int figure) {
  std::string s = svg;
  if (s.rfind("<?xml", 0) == 0) s = s.substr(s.find("?>") + 2);
  const std::string prefix = std::string("f").append(std::to_string(figure)).append("-clip");
  return ReplaceAll(ReplaceAll(s, "id=\"clip", "id=\"" + prefix), "url(#clip", "url(#" + prefix);
}

}  // namespace

std::string Base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int shift : {18, 12, 6, 0}) out += kAlphabet[(n >> shift) & 63];
  }
  if (i < bytes.size()) {
    unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

HtmlReport::HtmlReport(std::string title, std::string what) : title_(std::move(title)), what_(std::move(what)) {}

void HtmlReport::Markdown(const std::string& markdown) { body_ += MarkdownToHtml(markdown); }

void HtmlReport::Heading(const std::string& text) { body_ += "<h2>" + EscapeHtml(text) + "</h2>\n"; }

void HtmlReport::Figure(const std::string& svg_path, const std::string& caption) {
  body_ += "<figure>\n" + InlineSvg(ReadWhole(svg_path, "figure"), ++figures_) + "<figcaption>" + EscapeHtml(caption) +
           " <code>" + EscapeHtml(fs::path(svg_path).filename().string()) + "</code></figcaption></figure>\n";
}

void HtmlReport::Video(const std::string& mp4_path, const std::string& caption) {
  body_ += "<figure><video controls muted playsinline preload=\"metadata\" src=\"data:video/mp4;base64," +
           Base64(ReadWhole(mp4_path, "video")) + "\"></video><figcaption>" + EscapeHtml(caption) +
           "</figcaption></figure>\n";
}

void HtmlReport::TextFile(const std::string& summary, const std::string& path) {
  body_ += "<details><summary>" + EscapeHtml(summary) + "</summary><pre>" + EscapeHtml(ReadWhole(path, "file")) +
           "</pre></details>\n";
}

void HtmlReport::Write(const std::string& path) const {
  const std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                           "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
                           EscapeHtml(title_) + "</title>\n<style>" + kStyle + "</style>\n<script>" + kMediaCheck +
                           "</script>\n</head>\n<body>\n<h1>" + EscapeHtml(title_) + "</h1>\n<p class=\"what\">" +
                           EscapeHtml(what_) + "</p>\n" + body_ + "</body>\n</html>\n";
  WriteFileAtomically(path, page);
}

}  // namespace ppcbed
