#pragma once
// CSV cells as RFC 4180 writes and reads them: the dataset and evaluate tables
// hold names (pile files, object ids, model paths) that may contain a comma, a
// quote or a line end.
#include <istream>
#include <string>
#include <vector>

namespace unpile {

// A text cell: quoted when it holds a comma, a quote or a line end, its quotes doubled.
inline std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// The next record's cells, its quoted cells unquoted; a quoted cell may span
// lines, which are counted into `lines`. False at the end of the input.
inline bool readCsvRecord(std::istream& in, std::vector<std::string>& cells, int& lines) {
  cells.clear();
  std::string line;
  if (!std::getline(in, line)) return false;
  ++lines;
  std::string cell;
  bool quoted = false;
  for (std::size_t k = 0;; ++k) {
    if (k == line.size()) {
      if (!quoted) break;
      if (!std::getline(in, line)) break;  // an unterminated quote ends with the input
      ++lines;
      cell += '\n';
      k = static_cast<std::size_t>(-1);
      continue;
    }
    const char c = line[k];
    if (quoted) {
      if (c != '"') cell += c;
      else if (k + 1 < line.size() && line[k + 1] == '"') cell += '"', ++k;
      else quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(std::move(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(std::move(cell));
  return true;
}

}  // namespace unpile
