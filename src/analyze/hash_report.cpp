#include "analyze/hash_report.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace noisegen::analyze {
namespace {

std::string joined(const std::vector<std::uint64_t>& counts) {
  std::string out;
  for (std::uint64_t c : counts) out += (out.empty() ? "" : " ") + std::to_string(c);
  return out;
}

}  // namespace

std::string hashQualityJson(std::span<const HashQuality> hashes) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const HashQuality& h : hashes) {
    out.push_back({{"hash", h.hash},
                   {"dim", h.dim},
                   {"range", h.range},
                   {"digits", h.digits},
                   {"box_side", h.boxSide},
                   {"cells", h.cells},
                   {"distinct", h.distinct},
                   {"digit_ones", h.digitOnes},
                   {"max_digit_bias", h.maxDigitBias},
                   {"avalanche", h.avalanche},
                   {"max_avalanche_bias", h.maxAvalancheBias},
                   {"corner_use", h.cornerUse},
                   {"corner_use_row", h.cornerUseRow}});
  }
  return out.dump(2) + "\n";
}

std::string hashQualityTable(std::span<const HashQuality> hashes) {
  std::string out =
      "hash     dim  digits  box         distinct    digit bias  avalanche  worst pair  corner use "
      "in one row\n";
  for (const HashQuality& h : hashes) {
    char line[256];
    std::snprintf(line, sizeof line, "%-8s %-4d %-7d %-11s %-11llu %-11.4f %-10.4f %-11.4f %s\n",
                  h.hash.c_str(), h.dim, h.digits,
                  (std::to_string(h.boxSide) + "^" + std::to_string(h.dim)).c_str(),
                  static_cast<unsigned long long>(h.distinct), h.maxDigitBias, h.avalanche,
                  h.maxAvalancheBias, joined(h.cornerUseRow).c_str());
    out += line;
  }
  return out;
}

}  // namespace noisegen::analyze
