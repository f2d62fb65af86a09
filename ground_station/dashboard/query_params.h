// QueryReader: validates an HTTP request's query parameters once, at the edge.
//
// Every endpoint names the parameters it accepts; an unknown name, a repeated
// name, a value that does not parse completely, or a value out of its range is
// an error whose message names the parameter (the server answers 400 with it).
// Only the first error is kept: one clear message beats a list.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace swarm::dashboard {

// Same layout as httplib::Params, so a request's params pass straight in.
using QueryMap = std::multimap<std::string, std::string>;

class QueryReader {
 public:
  QueryReader(const QueryMap& params, const std::vector<std::string>& allowed);

  // A finite decimal number in [min, max]; `fallback` when absent.
  double Double(const std::string& name, double fallback, double min, double max);
  // A base-10 integer in [min, max]; `fallback` when absent.
  int64_t Int(const std::string& name, int64_t fallback, int64_t min, int64_t max);
  // An identifier (robot id, subject): 1-64 chars of [A-Za-z0-9_.:-]; `fallback` when absent.
  std::string Id(const std::string& name, const std::string& fallback);

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

 private:
  const std::string* Find(const std::string& name) const;
  void Fail(const std::string& message);
  // Double and Int: `what` names the kind in the error ("a number").
  template <typename T>
  T Number(const std::string& name, T fallback, T min, T max, const char* what);

  const QueryMap& params_;
  std::string error_;
};

}  // namespace swarm::dashboard
