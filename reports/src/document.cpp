#include "document.hpp"

namespace arcid::reports {

std::string html_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void Document::heading(int level, const std::string& text) {
  md_ += std::string(static_cast<std::size_t>(level), '#') + " " + text + "\n\n";
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "<" + tag + ">" chains.
  const std::string tag = std::to_string(level);
  html_.append("<h").append(tag).append(">").append(html_escape(text));
  html_.append("</h").append(tag).append(">\n");
}

void Document::paragraph(const std::string& text) {
  md_ += text + "\n\n";
  html_ += "<p>" + html_escape(text) + "</p>\n";
}

void Document::bullets(const std::vector<std::string>& items) {
  html_ += "<ul>\n";
  for (const auto& i : items) {
    md_ += "- " + i + "\n";
    html_ += "<li>" + html_escape(i) + "</li>\n";
  }
  md_ += "\n";
  html_ += "</ul>\n";
}

void Document::table(const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows,
                     const std::string& caption) {
  if (!caption.empty()) md_ += "*" + caption + "*\n\n";
  md_ += "|";
  for (const auto& h : header) md_ += " " + h + " |";
  md_ += "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) md_ += "---|";
  md_ += "\n";
  html_ += "<table>\n";
  if (!caption.empty()) html_ += "<caption>" + html_escape(caption) + "</caption>\n";
  html_ += "<tr>";
  for (const auto& h : header) html_ += "<th>" + html_escape(h) + "</th>";
  html_ += "</tr>\n";
  for (const auto& row : rows) {
    md_ += "|";
    html_ += "<tr>";
    for (const auto& f : row) {
      md_ += " " + f + " |";
      html_ += "<td>" + html_escape(f) + "</td>";
    }
    md_ += "\n";
    html_ += "</tr>\n";
  }
  md_ += "\n";
  html_ += "</table>\n";
}

void Document::figure(const std::string& stem, const std::string& caption) {
  md_ += "![" + caption + "](figures/" + stem + ".png)\n\n*" + caption + "*\n\n";
  html_ += "<figure><img src=\"figures/" + stem + ".svg\" alt=\"" + html_escape(caption) +
           "\"><figcaption>" + html_escape(caption) + "</figcaption></figure>\n";
}

void Document::code(const std::string& text) {
  md_ += "```\n" + text + "\n```\n\n";
  html_ += "<pre>" + html_escape(text) + "</pre>\n";
}

void Document::summary(const std::vector<std::string>& lines) {
  html_ += "<div class=\"summary\">\n";
  for (const auto& l : lines) {
    md_ += "> " + l + "\n>\n";
    html_ += "<p>" + html_escape(l) + "</p>\n";
  }
  md_ += "\n";
  html_ += "</div>\n";
}

void Document::append(const Document& other) {
  md_ += other.md_;
  html_ += other.html_;
}

std::string Document::html(const std::string& title) const {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
         html_escape(title) +
         "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;"
         "line-height:1.4}table{border-collapse:collapse;margin:1em 0;font-size:90%}"
         "td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}"
         "th{background:#eee}caption{font-style:italic;text-align:left}"
         "img{max-width:100%}figcaption{font-style:italic}pre{background:#f6f6f6;"
         "padding:.5em}.summary{border-left:4px solid #4477aa;background:#f2f6fb;"
         "padding:.2em 1em;margin:1em 0}</style></head>\n<body>\n" +
         html_ + "</body></html>\n";
}

}  // namespace arcid::reports
