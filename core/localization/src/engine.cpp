#include "routegraph/localization/engine.hpp"

#include "routegraph/error.hpp"

namespace routegraph::localization {

std::optional<Engine> parse_engine(const std::string& text) {
  for (Engine engine : {Engine::routeloc, Engine::shape, Engine::crosscheck})
    if (text == engine_name(engine)) return engine;
  return std::nullopt;
}

const char* engine_name(Engine engine) {
  switch (engine) {
    case Engine::routeloc: return "routeloc";
    case Engine::shape: return "shape";
    case Engine::crosscheck: return "crosscheck";
  }
  return "crosscheck";
}

EngineLocalizer::EngineLocalizer(Engine engine, const model::Topology& topology, double confident)
    : engine_(engine), confident_(confident) {
  if (!(confident >= 0.0 && confident <= 1.0)) throw ContractError("localizer: confident must be in [0, 1]");
  switch (engine) {
    case Engine::routeloc: {
      LocalizerOptions options;
      options.confident = confident;
      localizer_ = std::make_unique<RouteLocalizer>(topology, options);
      break;
    }
    case Engine::shape: {
      ShapeOptions options;
      options.confident = confident;
      localizer_ = std::make_unique<ShapeLocalizer>(topology, options);
      break;
    }
    case Engine::crosscheck: {
      CrossCheckOptions options;
      options.confident = confident;
      localizer_ = std::make_unique<CrossCheckLocalizer>(topology, options);
      break;
    }
  }
}

void EngineLocalizer::add(const drives::Sample& sample) {
  std::visit([&](auto& localizer) { localizer->add(sample); }, localizer_);
}

std::optional<Estimate> EngineLocalizer::estimate() const {
  return std::visit([](const auto& localizer) { return localizer->estimate(); }, localizer_);
}

std::vector<Estimate> EngineLocalizer::alternatives(std::size_t k) const {
  return std::visit([&](const auto& localizer) { return localizer->alternatives(k); }, localizer_);
}

const RouteGeneralizer& EngineLocalizer::generalizer() const {
  return std::visit([](const auto& localizer) -> const RouteGeneralizer& { return localizer->generalizer(); },
                    localizer_);
}

}  // namespace routegraph::localization
