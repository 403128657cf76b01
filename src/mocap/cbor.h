// Reading the CBOR documents of model files safely. cbor_document bounds the
// nesting depth (nlohmann's reader recurses once per level: a deeply nested
// file would overflow the stack). json_int and friends read integers:
// nlohmann's get<int>() converts a float (undefined behaviour when out of
// range) and wraps a large integer; these take only an integer that fits.
// Both throw Error (without the file: the caller adds it). Header-only, for
// the upper floors' model files (which link nlohmann_json).
#pragma once

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "motiongen/mocap/error.h"

namespace motiongen {

namespace cbor_detail {

// Parses nothing: stops (returns false) where the nesting passes `limit`.
class DepthCheck : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit DepthCheck(int limit) : limit_(limit) {}
  bool too_deep() const { return too_deep_; }
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return enter(); }
  bool key(string_t&) override { return true; }
  bool end_object() override { return leave(); }
  bool start_array(std::size_t) override { return enter(); }
  bool end_array() override { return leave(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  bool enter() {
    too_deep_ = ++depth_ > limit_;
    return !too_deep_;
  }
  bool leave() {
    --depth_;
    return true;
  }
  int limit_, depth_ = 0;
  bool too_deep_ = false;
};

}  // namespace cbor_detail

// The document in `bytes`; nlohmann::json::exception when it is not CBOR.
inline nlohmann::json cbor_document(const std::string& bytes, int max_depth = 32) {
  cbor_detail::DepthCheck check(max_depth);
  nlohmann::json::sax_parse(bytes, &check, nlohmann::json::input_format_t::cbor);
  if (check.too_deep()) throw Error("model file nested more than " + std::to_string(max_depth) + " levels deep");
  return nlohmann::json::from_cbor(bytes);
}

// `what` names the value in the message ("setting 'window'").
template <typename Int>
Int json_int(const nlohmann::json& v, const std::string& what) {
  using limits = std::numeric_limits<Int>;
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u <= static_cast<std::uint64_t>(limits::max())) return static_cast<Int>(u);
  } else if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    if (i >= static_cast<std::int64_t>(limits::min()) &&
        (i < 0 || static_cast<std::uint64_t>(i) <= static_cast<std::uint64_t>(limits::max())))
      return static_cast<Int>(i);
  }
  throw Error(what + " is not an integer in range");
}

template <typename Int>
std::vector<Int> json_ints(const nlohmann::json& v, const std::string& what) {
  if (!v.is_array()) throw Error(what + " is not a list of integers");
  std::vector<Int> out;
  out.reserve(v.size());
  for (const auto& x : v) out.push_back(json_int<Int>(x, what));
  return out;
}

// obj[key] when obj has it, else `fallback`.
template <typename Int>
Int json_int_or(const nlohmann::json& obj, const char* key, Int fallback, const std::string& what) {
  return obj.contains(key) ? json_int<Int>(obj.at(key), what) : fallback;
}

}  // namespace motiongen
