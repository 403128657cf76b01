#include "data/file_facts.h"

#include <openssl/evp.h>

namespace motiongen::data {

std::string sha256_hex(const std::string& data) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(data.data(), data.size(), md, &len, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < len; ++i) {
    out += hex[md[i] >> 4];
    out += hex[md[i] & 15];
  }
  return out;
}

std::string line_endings(const std::string& data) {
  std::size_t crlf = 0, lf = 0;
  for (std::size_t i = 0; i < data.size(); ++i)
    if (data[i] == '\n') (i > 0 && data[i - 1] == '\r' ? crlf : lf)++;
  if (crlf && lf) return "mixed";
  return crlf ? "CRLF" : "LF";
}

}  // namespace motiongen::data
