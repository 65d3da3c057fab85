#include "stats/isa.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace noisegen::stats {
namespace {

bool startsWith(std::string_view text, std::string_view prefix) {
  return text.substr(0, prefix.size()) == prefix;
}

bool isWordChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
}

struct Line {
  std::string_view word;     // the mnemonic, or the label's name
  std::string_view operand;  // the first operand (a branch's target)
  bool label = false;
};

// "\tv_add_f32 v1, v2 ; 0a" -> {v_add_f32, v1}; "BB3:" -> label BB3; else empty.
Line parse(std::string_view text) {
  Line line;
  std::size_t start = 0;
  while (start < text.size() && std::isspace(static_cast<unsigned char>(text[start]))) ++start;
  std::size_t end = start;
  while (end < text.size() && isWordChar(text[end])) ++end;
  line.word = text.substr(start, end - start);
  if (line.word.empty() || !std::isalpha(static_cast<unsigned char>(line.word[0]))) return {};
  if (end < text.size() && text[end] == ':') {
    line.label = true;
    return line;
  }
  std::size_t operand = end;
  while (operand < text.size() && text[operand] == ' ') ++operand;
  std::size_t operandEnd = operand;
  while (operandEnd < text.size() && isWordChar(text[operandEnd])) ++operandEnd;
  line.operand = text.substr(operand, operandEnd - operand);
  return line;
}

bool isSlowAlu(std::string_view word) {
  if (!startsWith(word, "v_")) return false;
  for (std::string_view prefix :
       {"v_mul_lo_u32", "v_mul_hi_u32", "v_mul_lo_i32", "v_mul_hi_i32", "v_mad_u64_u32",
        "v_mad_i64_i32", "v_rcp_", "v_rsq_", "v_sqrt_", "v_exp_", "v_log_", "v_sin_", "v_cos_"}) {
    if (startsWith(word, prefix)) return true;
  }
  return word.find("_f64") != std::string_view::npos;
}

IsaTally tallyOf(std::string_view word) {
  IsaTally tally;
  tally.instructions = 1;
  tally.slowAlu = isSlowAlu(word) ? 1 : 0;
  if (startsWith(word, "image_sample") || startsWith(word, "image_gather4")) {
    tally.imageSamples = 1;
    tally.vmemLoads = 1;
  } else if (startsWith(word, "image_load")) {
    tally.vmemLoads = 1;
  } else if (startsWith(word, "buffer_load") || startsWith(word, "tbuffer_load") ||
             startsWith(word, "global_load")) {
    tally.bufferLoads = 1;
    tally.vmemLoads = 1;
  } else if (startsWith(word, "scratch_load")) {
    tally.scratchLoads = 1;
  } else if (startsWith(word, "buffer_store") || startsWith(word, "tbuffer_store") ||
             startsWith(word, "global_store") || startsWith(word, "image_store")) {
    tally.vmemStores = 1;
  } else if (startsWith(word, "s_load") || startsWith(word, "s_buffer_load")) {
    tally.scalarLoads = 1;
  }
  return tally;
}

}  // namespace

IsaTally& IsaTally::operator+=(const IsaTally& other) {
  instructions += other.instructions;
  vmemLoads += other.vmemLoads;
  imageSamples += other.imageSamples;
  bufferLoads += other.bufferLoads;
  scratchLoads += other.scratchLoads;
  vmemStores += other.vmemStores;
  scalarLoads += other.scalarLoads;
  slowAlu += other.slowAlu;
  return *this;
}

IsaTally IsaTally::operator*(double passes) const {
  IsaTally out = *this;
  out.instructions *= passes;
  out.vmemLoads *= passes;
  out.imageSamples *= passes;
  out.bufferLoads *= passes;
  out.scratchLoads *= passes;
  out.vmemStores *= passes;
  out.scalarLoads *= passes;
  out.slowAlu *= passes;
  return out;
}

IsaTally IsaCounts::total() const { return executed({1.0, 1.0}); }

IsaTally IsaCounts::executed(const std::array<double, 2>& passes) const {
  IsaTally out = byLoopDepth[0];
  out += byLoopDepth[1] * passes[0];
  out += byLoopDepth[2] * passes[1];
  return out;
}

IsaCounts countIsa(std::string_view disassembly) {
  std::vector<Line> instructions;
  std::map<std::string_view, std::size_t> labels;  // label -> index of the next instruction
  std::size_t start = 0;
  while (start < disassembly.size()) {
    std::size_t end = disassembly.find('\n', start);
    if (end == std::string_view::npos) end = disassembly.size();
    const Line line = parse(disassembly.substr(start, end - start));
    start = end + 1;
    if (line.word.empty()) continue;
    if (line.label) {
      labels[line.word] = instructions.size();
    } else {
      instructions.push_back(line);
    }
  }
  // A branch to a label at or before it closes a loop over [label, branch].
  std::vector<int> depth(instructions.size(), 0);
  for (std::size_t i = 0; i < instructions.size(); ++i) {
    if (!startsWith(instructions[i].word, "s_branch") &&
        !startsWith(instructions[i].word, "s_cbranch"))
      continue;
    const auto target = labels.find(instructions[i].operand);
    if (target == labels.end() || target->second > i) continue;
    for (std::size_t k = target->second; k <= i; ++k) ++depth[k];
  }
  IsaCounts counts;
  for (std::size_t i = 0; i < instructions.size(); ++i) {
    counts.byLoopDepth[static_cast<std::size_t>(std::min(depth[i], 2))] +=
        tallyOf(instructions[i].word);
  }
  return counts;
}

}  // namespace noisegen::stats
