#pragma once
// Saving and loading the fruit instance map as plain text (one instance a line, every number at
// full precision so a round trip is exact), and a JSON dump for scripts and reviews.
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "services/fruit_map.hpp"

namespace dronebee::estimation {

class FruitMapFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void writeFruitMapText(const std::vector<services::FruitInstance>& instances, std::ostream& out);
/// `source` names the stream in errors ("file:line: ...").
std::vector<services::FruitInstance> readFruitMapText(std::istream& in, const std::string& source);

/// File versions; throw FruitMapFormatError naming the file (and line) on any failure.
void saveFruitMap(const std::vector<services::FruitInstance>& instances, const std::string& path);
std::vector<services::FruitInstance> loadFruitMap(const std::string& path);

void writeFruitMapJson(const std::vector<services::FruitInstance>& instances, std::ostream& out);

}  // namespace dronebee::estimation
