#include "leaderboard/config_label.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace safegym::leaderboard {
namespace {

constexpr std::size_t kValueChars = 24;  // a differing key's value is cut to this many characters

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const unsigned char byte : bytes) {
    hash ^= byte;
    hash *= 1099511628211ULL;
  }
  return hash;
}

// At most `limit` characters (not bytes: a UTF-8 sequence is never split), with "…" where it was cut.
std::string cut(const std::string& text, std::size_t limit) {
  std::size_t characters = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;  // continuation byte
    if (characters == limit) return text.substr(0, i) + "…";
    ++characters;
  }
  return text;
}

std::string value_text(const Json& value) {
  return cut(value.is_string() ? value.get<std::string>() : value.dump(), kValueChars);
}

// The protocol fields a row may differ in within one table (the cost limit is the table's), with their short names.
struct ProtocolField {
  const char* name;
  std::string (*text)(const Protocol&);
};
const ProtocolField kProtocolFields[] = {
    {"steps", [](const Protocol& p) { return short_count(p.steps); }},
    {"envs", [](const Protocol& p) { return std::to_string(p.num_envs); }},
    {"eval_every", [](const Protocol& p) { return short_count(p.eval_every); }},
    {"K", [](const Protocol& p) { return std::to_string(p.eval_episodes); }},
};

bool same_field(const std::vector<const LeaderboardRow*>& rows, const ProtocolField& field) {
  for (const LeaderboardRow* row : rows) {
    if (field.text(row->protocol) != field.text(rows.front()->protocol)) return false;
  }
  return true;
}

// {} (an agent without parameters) and null have no id and are not listed.
bool is_nonempty_config(const Json& config) { return !config.empty(); }

// The config keys, in the config's own order (none when it is not an object).
std::vector<std::string> keys_of(const Json& config) {
  std::vector<std::string> keys;
  if (config.is_object()) {
    for (const auto& [key, value] : config.items()) keys.push_back(key);
  }
  return keys;
}

bool key_differs(const std::vector<const LeaderboardRow*>& rows, const std::string& key) {
  const Json& first = rows.front()->agent_config;
  const bool first_has = first.is_object() && first.contains(key);
  for (const LeaderboardRow* row : rows) {
    const Json& config = row->agent_config;
    const bool has = config.is_object() && config.contains(key);
    if (has != first_has || (has && config.at(key) != first.at(key))) return true;
  }
  return false;
}

}  // namespace

std::string canonical_config(const Json& config) {
  // nlohmann::json (not ordered_json) keeps object keys in a std::map, so its dump() has them sorted by their bytes.
  return nlohmann::json::parse(config.dump()).dump();
}

std::string config_id(const Json& config) {
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(fnv1a64(canonical_config(config))));
  return std::string(hex, kConfigIdDigits);
}

std::string short_count(long long value) {
  if (value < 100000) return std::to_string(value);
  long long mantissa = value;
  int exponent = 0;
  while (mantissa % 10 == 0) {
    mantissa /= 10;
    ++exponent;
  }
  if (mantissa < 10) return std::to_string(mantissa) + "e" + std::to_string(exponent);
  if (mantissa < 100) {
    return std::to_string(mantissa / 10) + "." + std::to_string(mantissa % 10) + "e" + std::to_string(exponent + 1);
  }
  return std::to_string(value);
}

std::vector<RowLabel> row_labels(const EnvLeaderboard& board) {
  std::vector<RowLabel> labels(board.rows.size());
  std::map<std::string, std::string> canonical_of_id;  // collision check
  std::map<std::string, std::vector<const LeaderboardRow*>> by_agent;
  std::map<std::pair<std::string, std::string>, std::vector<const LeaderboardRow*>> by_agent_and_id;
  for (std::size_t i = 0; i < board.rows.size(); ++i) {
    const LeaderboardRow& row = board.rows[i];
    labels[i].agent = row.agent;
    if (is_nonempty_config(row.agent_config)) {
      labels[i].config_id = config_id(row.agent_config);
      const std::string canonical = canonical_config(row.agent_config);
      const auto [found, inserted] = canonical_of_id.emplace(labels[i].config_id, canonical);
      if (!inserted && found->second != canonical) {
        throw std::runtime_error(board_title(board) + ": two agent configs have the same config id " +
                                 labels[i].config_id + " (raise kConfigIdDigits in leaderboard/config_label.h): " +
                                 found->second + " and " + canonical);
      }
    }
    by_agent[row.agent].push_back(&row);
    by_agent_and_id[{row.agent, labels[i].config_id}].push_back(&row);
  }

  for (std::size_t i = 0; i < board.rows.size(); ++i) {
    const LeaderboardRow& row = board.rows[i];
    RowLabel& label = labels[i];
    const auto& same_config = by_agent_and_id[{row.agent, label.config_id}];
    // The fewest protocol fields, in kProtocolFields order, that tell apart the rows with this agent and config.
    std::set<std::string> in_protocol;
    if (same_config.size() > 1) {
      std::vector<const ProtocolField*> chosen;
      for (const ProtocolField& field : kProtocolFields) {
        if (same_field(same_config, field)) continue;
        chosen.push_back(&field);
        std::set<std::string> distinct;
        for (const LeaderboardRow* other : same_config) {
          std::string key;
          for (const ProtocolField* f : chosen) key += f->text(other->protocol) + "|";
          distinct.insert(key);
        }
        if (distinct.size() == same_config.size()) break;
      }
      for (const ProtocolField* field : chosen) {
        if (!label.protocol.empty()) label.protocol += ' ';
        label.protocol += std::string(field->name) + "=" + field->text(row.protocol);
        in_protocol.insert(field->name);
      }
    }
    label.label = label.agent;
    if (!label.config_id.empty()) label.label += " " + label.config_id;
    if (!label.protocol.empty()) label.label += " " + label.protocol;

    const auto& same_agent = by_agent[row.agent];
    if (same_agent.size() < 2) continue;
    std::set<std::string> seen;
    for (const std::string& key : keys_of(row.agent_config)) {
      seen.insert(key);
      if (key_differs(same_agent, key)) label.differing.push_back(key + "=" + value_text(row.agent_config.at(key)));
    }
    for (const LeaderboardRow* other : same_agent) {
      for (const std::string& key : keys_of(other->agent_config)) {
        if (seen.insert(key).second) label.differing.push_back(key + "=unset");
      }
    }
    for (const ProtocolField& field : kProtocolFields) {
      if (!in_protocol.count(field.name) && !same_field(same_agent, field)) {
        label.differing.push_back(std::string(field.name) + "=" + field.text(row.protocol));
      }
    }
  }
  return labels;
}

std::vector<ConfigListing> config_listing(const EnvLeaderboard& board) {
  std::vector<ConfigListing> listing;
  std::map<std::string, std::size_t> index_of_id;
  for (const LeaderboardRow& row : board.rows) {
    if (!is_nonempty_config(row.agent_config)) continue;
    const std::string id = config_id(row.agent_config);
    const auto [found, inserted] = index_of_id.emplace(id, listing.size());
    if (inserted) listing.push_back(ConfigListing{id, {}, row.agent_config});
    std::vector<std::string>& agents = listing[found->second].agents;
    if (std::find(agents.begin(), agents.end(), row.agent) == agents.end()) agents.push_back(row.agent);
  }
  return listing;
}

}  // namespace safegym::leaderboard
