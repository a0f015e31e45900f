// Small text helpers of the file readers (CSV tables, Abaqus decks, set names).
#pragma once

#include <string>
#include <vector>

namespace flexstress {

/// `s` without leading and trailing blanks, tabs and carriage returns.
std::string Trim(const std::string& s);

/// The comma-separated fields of `line`, each trimmed; a trailing comma gives an empty last field.
std::vector<std::string> SplitCommas(const std::string& line);

/// `s` in upper case (ASCII).
std::string UpperCase(std::string s);

}  // namespace flexstress
