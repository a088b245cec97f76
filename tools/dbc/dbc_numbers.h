// Numbers in DBC words, read exactly and locale-independently (std::from_chars): a factor of
// "0.1" must become the same double Python's float("0.1") gives, whatever LC_NUMERIC says.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace flipnet::tools {

// Decimal digits only, with an optional leading '+'. nullopt if not that or above UINT64_MAX.
std::optional<uint64_t> parse_dbc_unsigned(const std::string& word);

// An optional sign and decimal digits. nullopt if not that or outside int64_t.
std::optional<int64_t> parse_dbc_integer(const std::string& word);

// An optional sign, digits with an optional fraction, an optional exponent ("1", "-0.5",
// "1E-005", "2."). nullopt for anything else, including "inf", "nan" and hex, and for values
// that overflow a double.
std::optional<double> parse_dbc_number(const std::string& word);

}  // namespace flipnet::tools
