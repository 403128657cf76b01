#include "motiongen/mocap/expmap_txt.h"

#include "motiongen/mocap/error.h"
#include "motiongen/mocap/io.h"
#include "motiongen/mocap/text.h"

namespace motiongen {

ExpmapSequence parse_expmap_txt(std::string_view data, int keep) {
  if (keep < 1) throw Error("row step must be >= 1");
  ExpmapSequence seq;
  text::LineReader reader(data);
  std::string_view line;
  int row = 0;
  while (reader.next(line)) {
    const int ln = reader.line_number();
    if (text::trim(line).empty()) continue;
    const bool kept = row++ % keep == 0;
    if (!kept) continue;
    int count = 0;
    std::size_t start = 0;
    while (start <= line.size()) {
      const std::size_t comma = line.find(',', start);
      const std::string_view cell =
          text::trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      const bool last = comma == std::string_view::npos;
      if (!(last && cell.empty() && count > 0)) {  // a trailing comma
        double v = 0;
        const auto st = text::parse_number(cell, v);
        if (st != text::NumberStatus::ok)
          fail(ln, "value " + std::to_string(count + 1) + ": " + text::describe(st, cell));
        seq.data.push_back(v);
        ++count;
      }
      if (last) break;
      start = comma + 1;
    }
    if (seq.frames == 0)
      seq.values = count;
    else if (count != seq.values)
      fail(ln, "row has " + std::to_string(count) + " values; the first row has " + std::to_string(seq.values));
    ++seq.frames;
  }
  if (seq.frames == 0) fail(0, "empty file: no frames");
  return seq;
}

ExpmapSequence load_expmap_txt(const std::string& path, int keep) {
  const std::string data = read_file(path);
  try {
    return parse_expmap_txt(data, keep);
  } catch (const Error& e) {
    rethrow_with_file(e, path);
  }
}

}  // namespace motiongen
