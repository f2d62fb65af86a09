// Which Vicon subjects the bridge publishes, and under which name.
//
// Tracker names objects as the operator typed them ("epuck11"); the rest of
// the system keys robots by their id ("epuck-11"). A SubjectMap renames and
// filters: with no entries every subject passes under its own name; with
// entries only the mapped subjects pass, unless pass_unmapped is set.
//
// Sources: command-line entries "VICON=PUBLISHED" and/or a YAML file
//
//     subjects:            # Vicon name: published subject name
//       epuck11: epuck-11
//       epuck12: epuck-12
//     pass_unmapped: false # optional, default false
//
// Errors throw std::invalid_argument naming the entry, or the file, line and key.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::vicon {

class SubjectMap {
 public:
  SubjectMap() = default;

  // Adds one "VICON=PUBLISHED" entry. Throws on a malformed entry, on a
  // Vicon name mapped twice, or on two Vicon names mapped to one published name.
  void AddEntry(std::string_view entry);
  void Add(const std::string& vicon_name, const std::string& published_name, const std::string& where);
  // Adds the entries of a YAML file (format above).
  void LoadYamlFile(const std::string& path);

  void set_pass_unmapped(bool pass) { pass_unmapped_ = pass; }
  bool pass_unmapped() const { return pass_unmapped_; }
  bool empty() const { return map_.empty(); }

  // The published name for a Vicon subject, or nullopt if it is filtered out.
  std::optional<std::string> Map(const std::string& vicon_name) const;

  // Vicon names with an explicit entry, sorted.
  std::vector<std::string> MappedViconNames() const;

 private:
  std::map<std::string, std::string, std::less<>> map_;       // vicon -> published
  std::map<std::string, std::string, std::less<>> reverse_;   // published -> vicon
  bool pass_unmapped_ = false;
};

// True if `name` is a usable subject name: non-empty, printable ASCII.
bool IsValidSubjectName(std::string_view name);

}  // namespace swarm::vicon
