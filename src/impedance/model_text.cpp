// The path and text forms of the models/vsa/*.yaml readers of model_yaml.hpp (the whole
// experiment's are in evaluation.cpp): a caller of the library never holds a yaml::Field.
#include "bioaware/impedance/model_text.hpp"

#include "bioaware/core/yaml.hpp"
#include "model_yaml.hpp"

namespace bioaware::impedance {

VsaModel loadVsaModel(const std::string& path) { return readVsaModel(yaml::loadFile(path)["model"]); }

VsaModel parseVsaModel(const std::string& yaml_text, const std::string& source) {
  return readVsaModel(yaml::loadString(yaml_text, source));
}

SimulationConfig loadSimulationConfig(const std::string& path) {
  return readSimulationConfig(yaml::loadFile(path)["experiment"]);
}

SimulationConfig parseSimulationConfig(const std::string& yaml_text, const std::string& source) {
  return readSimulationConfig(yaml::loadString(yaml_text, source));
}

ImpedanceObserverConfig loadObserverConfig(const std::string& path, double sample_time_s) {
  return yaml::readWhole(yaml::loadFile(path),
                         [sample_time_s](const yaml::Field& root) { return readObserverConfig(root, sample_time_s); });
}

ImpedanceObserverConfig parseObserverConfig(const std::string& yaml_text, const std::string& source,
                                            double sample_time_s) {
  return yaml::readWhole(yaml::loadString(yaml_text, source),
                         [sample_time_s](const yaml::Field& root) { return readObserverConfig(root, sample_time_s); });
}

ImpedanceRegime parseRegime(const std::string& yaml_text, const std::string& source, const ImpedanceRegime& base,
                            const std::string& name) {
  return readRegime(yaml::loadString(yaml_text, source), base, name);
}

RegimeGrid loadRegimeGrid(const std::string& path, const ImpedanceRegime& base, bool quick) {
  const yaml::Field root = yaml::loadFile(path);
  return readRegimeGrid(quick ? root["regime_search"]["quick"] : root["regime_search"], base);
}

RegimeGrid parseRegimeGrid(const std::string& yaml_text, const std::string& source, const ImpedanceRegime& base) {
  return readRegimeGrid(yaml::loadString(yaml_text, source), base);
}

ThesisFigure loadThesisFigure(const std::string& path) { return readThesisFigure(yaml::loadFile(path)["thesis_figure"]); }

ThesisFigure parseThesisFigure(const std::string& yaml_text, const std::string& source) {
  return readThesisFigure(yaml::loadString(yaml_text, source));
}

std::vector<CombinedStart> loadCombinedGrid(const std::string& path) {
  return readCombinedGrid(yaml::loadFile(path)["combined_conditions"]);
}

std::vector<CombinedStart> parseCombinedGrid(const std::string& yaml_text, const std::string& source) {
  return readCombinedGrid(yaml::loadString(yaml_text, source));
}

}  // namespace bioaware::impedance
