// Internal: a small document model rendered both as Markdown and as a self-contained HTML page,
// so every section is written once.
#pragma once

#include <string>
#include <vector>

namespace arcid::reports {

class Document {
 public:
  void heading(int level, const std::string& text);
  void paragraph(const std::string& text);
  void bullets(const std::vector<std::string>& items);
  void table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows, const std::string& caption);
  // A figure rendered to figures/<stem>.svg and .png (the page shows the SVG, Markdown the PNG).
  void figure(const std::string& stem, const std::string& caption);
  void code(const std::string& text);
  // A section's opening summary (a short block of lines, set apart from the body).
  void summary(const std::vector<std::string>& lines);
  // Appends another document's content (a section body written separately).
  void append(const Document& other);

  [[nodiscard]] const std::string& markdown() const { return md_; }
  [[nodiscard]] std::string html(const std::string& title) const;

 private:
  std::string md_;
  std::string html_;
};

std::string html_escape(const std::string& s);

}  // namespace arcid::reports
