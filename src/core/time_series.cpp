// Time series of named channels.
#include "bioaware/core/time_series.hpp"

#include <stdexcept>

#include "bioaware/core/csv.hpp"

namespace bioaware {

TimeSeries::TimeSeries(std::vector<std::string> channel_names)
    : names_(std::move(channel_names)), data_(names_.size()) {}

void TimeSeries::append(double t_s, const std::vector<double>& values) {
  if (values.size() != names_.size()) {
    throw std::invalid_argument("TimeSeries::append: " + std::to_string(values.size()) +
                                " values for " + std::to_string(names_.size()) + " channels");
  }
  t_.push_back(t_s);
  for (std::size_t i = 0; i < values.size(); ++i) data_[i].push_back(values[i]);
}

void TimeSeries::reserve(std::size_t samples) {
  t_.reserve(samples);
  for (auto& d : data_) d.reserve(samples);
}

const std::vector<double>& TimeSeries::channel(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i) if (names_[i] == name) return data_[i];
  throw std::out_of_range("TimeSeries: no channel '" + name + "'");
}

void TimeSeries::writeCsv(const std::string& path) const {
  std::vector<std::string> header{"t_s"};
  header.insert(header.end(), names_.begin(), names_.end());
  CsvWriter w(path, header, 4096);
  std::vector<double> row(header.size());
  for (std::size_t k = 0; k < t_.size(); ++k) {
    row[0] = t_[k];
    for (std::size_t i = 0; i < names_.size(); ++i) row[i + 1] = data_[i][k];
    w.row(row);
  }
  w.flush();
}

}  // namespace bioaware
