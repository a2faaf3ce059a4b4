#pragma once
// LZF decompression (Marc Lehmann's liblzf format), the codec of PCL's
// "DATA binary_compressed" PCD files.
#include <cstddef>
#include <string>

namespace unpile {

// Exactly `out_size` bytes from `in`; std::runtime_error when the data is
// corrupt or does not decompress to that size.
std::string lzfDecompress(const char* in, std::size_t in_size, std::size_t out_size);

}  // namespace unpile
