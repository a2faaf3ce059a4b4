#include "lzf.hpp"

#include <algorithm>
#include <stdexcept>

namespace unpile {

// A control byte below 32 starts a run of control + 1 literal bytes; else its top
// three bits are the back-reference length - 2 (7: one more length byte follows)
// and its low five bits with the next byte the distance - 1.
std::string lzfDecompress(const char* in, std::size_t in_size, std::size_t out_size) {
  auto corrupt = [](const char* what) -> std::runtime_error {
    return std::runtime_error(std::string("corrupt LZF data: ") + what);
  };
  std::string out;
  out.reserve(std::min(out_size, in_size * 128));  // LZF expands at most ~100 times: no huge block for a bad header
  const auto* ip = reinterpret_cast<const unsigned char*>(in);
  const auto* const end = ip + in_size;
  while (ip < end) {
    const unsigned ctrl = *ip++;
    if (ctrl < 32) {
      const std::size_t n = ctrl + 1;
      if (static_cast<std::size_t>(end - ip) < n) throw corrupt("a literal run past the end of the input");
      if (out.size() + n > out_size) throw corrupt("more bytes than the header says");
      out.append(reinterpret_cast<const char*>(ip), n);
      ip += n;
      continue;
    }
    std::size_t length = ctrl >> 5;
    if (length == 7) {
      if (ip == end) throw corrupt("a length past the end of the input");
      length += *ip++;
    }
    length += 2;
    if (ip == end) throw corrupt("a reference past the end of the input");
    const std::size_t distance = ((ctrl & 0x1fu) << 8) + *ip++ + 1;
    if (distance > out.size()) throw corrupt("a reference before the start of the output");
    if (out.size() + length > out_size) throw corrupt("more bytes than the header says");
    for (std::size_t k = 0, from = out.size() - distance; k < length; ++k) out.push_back(out[from + k]);  // may overlap
  }
  if (out.size() != out_size) throw corrupt("fewer bytes than the header says");
  return out;
}

}  // namespace unpile
