#include "experiments/report/claims_reader.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include "geometry/base/file_error.h"

namespace replan::experiments {
namespace {

constexpr std::string_view claim_keys =
    "id, section, words, metric, kind, a, b, matched, settings, pooled, baseline, threshold, ratio, tolerance";

std::size_t line_of(const toml::node& node) { return node.source().begin.line; }

class ClaimsReader {
 public:
  explicit ClaimsReader(std::filesystem::path file) : file_(std::move(file)) {}

  std::vector<Claim> read() {
    const toml::table root = parse();
    std::vector<Claim> claims;
    for (const auto& [key, node] : root) {
      if (key.str() != "claim")
        fail(line_of(node), "unknown key '" + std::string(key.str()) + "' (expected [[claim]])");
    }
    const toml::array* entries = root["claim"].as_array();
    if (!entries || entries->empty()) fail(0, "has no [[claim]] entry");
    std::set<std::string> ids;
    for (const toml::node& entry : *entries) {
      const toml::table* table = entry.as_table();
      if (!table) fail(line_of(entry), "claim must be a table ([[claim]])");
      Claim claim = read_claim(*table);
      if (!ids.insert(claim.id).second) fail(claim.line, "claim id '" + claim.id + "' is used twice");
      claims.push_back(std::move(claim));
    }
    return claims;
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& problem) const {
    throw FileError(file_.string(), line, problem);
  }

  toml::table parse() const {
    std::ifstream in(file_, std::ios::binary);
    if (!in) fail(0, "cannot open the file");
    const std::string contents{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    try {
      return toml::parse(contents, file_.string());
    } catch (const toml::parse_error& error) {
      fail(error.source().begin.line, std::string(error.description()));
    }
  }

  Claim read_claim(const toml::table& table) const {
    Claim claim;
    claim.line = line_of(table);
    for (const auto& [key, node] : table) {
      if (!is_claim_key(key.str())) {
        fail(line_of(node),
             "unknown key '" + std::string(key.str()) + "' (a claim has " + std::string(claim_keys) + ")");
      }
    }
    claim.id = text(table, "id");
    claim.section = text(table, "section");
    claim.words = text(table, "words");
    const std::string metric = text(table, "metric");
    const std::optional<ClaimMetric> found_metric = metric_named(metric);
    if (!found_metric) {
      fail(line_of(*table.get("metric")), "metric '" + metric +
                                              "' is none of time, time_std, collision_checks, lookups, success_rate, " +
                                              "success_without_contact_rate");
    }
    claim.metric = *found_metric;
    const std::string kind = text(table, "kind");
    const std::optional<ClaimKind> found_kind = kind_named(kind);
    if (!found_kind) fail(line_of(*table.get("kind")), "kind '" + kind + "' is none of less, greater, ratio, drop");
    claim.kind = *found_kind;
    claim.a = names(table, "a");
    claim.settings = names(table, "settings");
    claim.matched = flag(table, "matched");
    claim.pooled = flag(table, "pooled");

    const bool drop = claim.kind == ClaimKind::drop;
    const bool ratio = claim.kind == ClaimKind::ratio;
    if (drop) {
      refuse(table, "b", "a drop compares a planner with itself in the baseline setting");
      refuse(table, "matched", "a drop has no b");
      refuse(table, "pooled", "a drop is decided setting by setting against its baseline");
      claim.baseline = text(table, "baseline");
    } else {
      refuse(table, "baseline", "only a drop has a baseline setting");
      claim.b = names(table, "b");
    }
    if (ratio) {
      refuse(table, "threshold", "a ratio claim has ratio and tolerance");
      claim.ratio = positive(table, "ratio");
      claim.tolerance = number(table, "tolerance");
      if (claim.tolerance < 0) fail(line_of(*table.get("tolerance")), "tolerance must not be negative");
    } else {
      refuse(table, "ratio", "only a ratio claim has a ratio (the others have threshold)");
      refuse(table, "tolerance", "only a ratio claim has a tolerance");
      if (table.contains("threshold")) claim.threshold = positive(table, "threshold");
    }
    if (claim.matched && claim.a.size() != claim.b.size()) {
      fail(line_of(*table.get("matched")), "matched needs a and b of the same length (a[i] against b[i])");
    }
    return claim;
  }

  static bool is_claim_key(std::string_view key) {
    for (std::size_t begin = 0; begin < claim_keys.size();) {
      const std::size_t end = std::min(claim_keys.find(", ", begin), claim_keys.size());
      if (claim_keys.substr(begin, end - begin) == key) return true;
      begin = end + 2;
    }
    return false;
  }

  const toml::node& required(const toml::table& table, std::string_view key) const {
    const toml::node* node = table.get(key);
    if (!node) fail(line_of(table), "claim needs " + std::string(key));
    return *node;
  }

  void refuse(const toml::table& table, std::string_view key, const std::string& reason) const {
    if (const toml::node* node = table.get(key))
      fail(line_of(*node), std::string(key) + " does not belong here: " + reason);
  }

  std::string text(const toml::table& table, std::string_view key) const {
    const toml::node& node = required(table, key);
    const auto* value = node.as_string();
    if (!value) fail(line_of(node), std::string(key) + " must be a string");
    if (value->get().empty()) fail(line_of(node), std::string(key) + " is empty");
    return value->get();
  }

  // A name or an array of names, none empty or twice.
  std::vector<std::string> names(const toml::table& table, std::string_view key) const {
    const toml::node& node = required(table, key);
    if (node.is_string()) return {text(table, key)};
    const toml::array* array = node.as_array();
    if (!array || array->empty())
      fail(line_of(node), std::string(key) + " must be a name or a nonempty array of names");
    std::vector<std::string> values;
    for (const toml::node& element : *array) {
      const auto* value = element.as_string();
      if (!value || value->get().empty()) fail(line_of(element), std::string(key) + " must hold nonempty strings");
      if (std::ranges::find(values, value->get()) != values.end()) {
        fail(line_of(element), std::string(key) + " names '" + value->get() + "' twice");
      }
      values.push_back(value->get());
    }
    return values;
  }

  bool flag(const toml::table& table, std::string_view key) const {
    const toml::node* node = table.get(key);
    if (!node) return false;
    const auto* value = node->as_boolean();
    if (!value) fail(line_of(*node), std::string(key) + " must be true or false");
    return value->get();
  }

  double number(const toml::table& table, std::string_view key) const {
    const toml::node& node = required(table, key);
    std::optional<double> value;
    if (const auto* decimal = node.as_floating_point()) value = decimal->get();
    if (const auto* integer = node.as_integer()) value = static_cast<double>(integer->get());
    if (!value || !std::isfinite(*value)) fail(line_of(node), std::string(key) + " must be a finite number");
    return *value;
  }

  double positive(const toml::table& table, std::string_view key) const {
    const double value = number(table, key);
    if (!(value > 0)) fail(line_of(*table.get(key)), std::string(key) + " must be positive");
    return value;
  }

  std::filesystem::path file_;
};

}  // namespace

std::vector<Claim> read_claims(const std::filesystem::path& file) { return ClaimsReader(file).read(); }

}  // namespace replan::experiments
