#pragma once
// YAML configuration with dotted keys ("sim.image_width") and command-line overrides
// (`--set key=value`, DESIGN.md convention 7). Every tunable constant of the project
// is read through here, with the paper's value as the default.
#include <memory>
#include <string>
#include <vector>

namespace o4a {

class Config {
 public:
  Config();  // empty
  ~Config();
  Config(const Config& other);
  Config& operator=(const Config& other);

  // InputError on a missing/malformed file. `base: FILE` (relative to the file's folder) loads
  // FILE first and overwrites only the keys given here; a key FILE lacks is an error.
  static Config Load(const std::string& path);
  // As Load, and a file without `base:` may only hold keys `reference` has (the full config,
  // configs/demo.yaml): a misspelled key is an InputError naming the file and the key.
  static Config Load(const std::string& path, const Config& reference);
  static Config FromString(const std::string& yaml_text, const std::string& source);

  // Applies "key=value"; the value is parsed as YAML (number, bool, string, list).
  // Unknown keys are rejected so that a typo does not silently do nothing.
  void Set(const std::string& assignment);
  // As Set, and a key this config lacks but `schema` (configs/demo.yaml, which lists every key)
  // has is added: a config or an older bundle that leaves a key to its default can still set it.
  void Set(const std::string& assignment, const Config& schema);
  // Like Set, but creates the key when it does not exist (for flags such as --image-size).
  void Override(const std::string& key, const std::string& value);

  bool Has(const std::string& key) const;
  // Copies the keys of `defaults` under `section` ("train_ik") that this config lacks: a
  // config saved before a section existed (an older bundle's) gains its defaults.
  void AddMissing(const Config& defaults, const std::string& section);
  // Copies every key of `from` under `section`, overwriting: a bundle records the settings
  // a later stage (train fk, train geodesic) ran with.
  void CopySection(const Config& from, const std::string& section);
  double GetDouble(const std::string& key, double fallback) const;
  long long GetInt(const std::string& key, long long fallback) const;
  bool GetBool(const std::string& key, bool fallback) const;
  std::string GetString(const std::string& key, const std::string& fallback) const;
  std::vector<double> GetDoubleList(const std::string& key, const std::vector<double>& fallback) const;

  std::string ToYaml() const;
  const std::string& source() const { return source_; }

 private:
  // depth: bases followed so far; reference: the keys a file without `base:` may hold (or null)
  static Config Load(const std::string& path, int depth, const Config* reference);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string source_;
};

}  // namespace o4a
