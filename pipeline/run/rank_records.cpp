#include "run/rank_records.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace gp {

std::string rank_records(const std::vector<RealisationPtr>& planned, const std::vector<std::size_t>& mine,
                         bool interrupted) {
  nlohmann::json records = nlohmann::json::array();
  for (std::size_t i : mine) {
    const Realisation& u = *planned.at(i);
    records.push_back({{"position", i},
                       {"label", u.label},
                       {"outcome", u.outcome},
                       {"seconds", u.seconds},
                       {"failure", u.failure}});
  }
  return nlohmann::json{{"interrupted", interrupted}, {"realisations", records}}.dump();
}

bool apply_rank_records(const std::string& text, int from, const std::vector<RealisationPtr>& planned) {
  const auto bad = [&](const std::string& why) {
    return std::runtime_error("the records of rank " + std::to_string(from) + " " + why +
                              " (were the ranks given the same workflow?)");
  };
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.contains("realisations")) throw bad("are not readable");
  for (const nlohmann::json& r : j.at("realisations")) {
    const std::size_t i = r.at("position").get<std::size_t>();
    if (i >= planned.size() || planned[i]->label != r.at("label").get<std::string>())
      throw bad("name a realisation this rank did not plan");
    Realisation& u = *planned[i];
    u.rank = from;
    u.outcome = r.at("outcome").get<std::map<std::string, std::string>>();
    u.seconds = r.at("seconds").get<std::map<std::string, double>>();
    u.failure = r.at("failure").get<std::string>();
  }
  return j.at("interrupted").get<bool>();
}

}  // namespace gp
