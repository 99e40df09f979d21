#include "o4a/core/config.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <sstream>

#include "o4a/core/errors.h"
#include "o4a/core/text_file.h"

namespace o4a {

struct Config::Impl {
  YAML::Node root = YAML::Node(YAML::NodeType::Map);
};

namespace {

// The names of a dotted key; none when a name is empty ("", ".a", "a..b", "a."): not a key.
std::vector<std::string> SplitKey(const std::string& key) {
  std::vector<std::string> parts;
  if (key.empty() || key.front() == '.' || key.back() == '.') return parts;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) {
    if (part.empty()) return {};
    parts.push_back(part);
  }
  return parts;
}

// Returns an invalid node when any part of the path is missing. yaml-cpp's operator[]
// on a non-const node inserts, so lookups walk through const references, rebinding a handle
// (copying a Node shares the tree; cloning it per lookup had made every key cost the whole tree).
// A map key may itself hold dots (tuned.yaml: `o4a: {nav.stop_threshold: …}`): when a part is
// missing, the rest of the path is tried as one literal key.
YAML::Node Find(const YAML::Node& root, const std::string& key) {
  YAML::Node node = root;
  const auto parts = SplitKey(key);
  if (parts.empty()) return YAML::Node(YAML::NodeType::Undefined);
  for (size_t i = 0; i < parts.size(); ++i) {
    if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& const_node = node;
    YAML::Node child = const_node[parts[i]];
    if (!child.IsDefined()) {
      std::string rest = parts[i];
      for (size_t j = i + 1; j < parts.size(); ++j) rest += "." + parts[j];
      const YAML::Node literal = const_node[rest];
      return i + 1 < parts.size() && literal.IsDefined() ? literal : YAML::Node(YAML::NodeType::Undefined);
    }
    node.reset(child);  // yaml-cpp: operator= would assign the value, not rebind
  }
  return node;
}

template <typename T>
T As(const YAML::Node& root, const std::string& key, const T& fallback, const std::string& source,
     const char* type_name) {
  YAML::Node node = Find(root, key);
  if (!node.IsDefined() || node.IsNull()) return fallback;
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(source, key, std::string("expected ") + type_name + ", got '" + YAML::Dump(node) + "'");
  }
}

}  // namespace

Config::Config() : impl_(std::make_unique<Impl>()), source_("<defaults>") {}
Config::~Config() = default;
Config::Config(const Config& other) : impl_(std::make_unique<Impl>()), source_(other.source_) {
  impl_->root = YAML::Clone(other.impl_->root);
}
Config& Config::operator=(const Config& other) {
  if (this != &other) {
    impl_->root = YAML::Clone(other.impl_->root);
    source_ = other.source_;
  }
  return *this;
}

namespace {

// Keys are names: a sequence or mapping as a key (`? [a, b]`) would escape as YAML's bad conversion
// wherever keys are read as strings.
void CheckKeysAreScalars(const YAML::Node& node, const std::string& source) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      if (!kv.first.IsScalar())
        throw InputError(source, "", "a key must be a name, not '" + YAML::Dump(kv.first) + "'");
      CheckKeysAreScalars(kv.second, source);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) CheckKeysAreScalars(item, source);
  }
}

// An empty document is an empty config; anything but a mapping is an error naming `source`.
YAML::Node AsMapping(YAML::Node root, const std::string& source) {
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw InputError(source, "", "a config must be a YAML mapping");
  CheckKeysAreScalars(root, source);
  return root;
}

YAML::Node LoadMapping(const std::string& path) {
  const std::string text = ReadTextFile(path, "config file");
  try {
    return AsMapping(YAML::Load(text), path);
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("malformed YAML: ") + e.what());
  }
}

// Applies `write(key, value)` to every leaf key of `source` under `section`.
template <typename Write>
void ForEachLeaf(const YAML::Node& source, const std::string& section, const Write& write) {
  const YAML::Node from = YAML::Clone(Find(source, section));  // `write` may change `source`
  if (!from.IsDefined() || !from.IsMap()) return;
  for (const auto& kv : from) {
    const std::string key = section + "." + kv.first.as<std::string>();
    if (kv.second.IsMap())
      ForEachLeaf(source, key, write);
    else
      write(key, YAML::Dump(kv.second));
  }
}

}  // namespace

Config Config::Load(const std::string& path) { return Load(path, 0, nullptr); }
Config Config::Load(const std::string& path, const Config& reference) { return Load(path, 0, &reference); }

// `base: FILE` (relative to this file's folder): FILE's config, with this file's leaves written over
// it one by one. A key FILE lacks is a typo, as with --set.
Config Config::Load(const std::string& path, int depth, const Config* reference) {
  YAML::Node root = LoadMapping(path);
  const YAML::Node& const_root = root;
  const YAML::Node base = const_root["base"];
  if (!base.IsDefined()) {
    if (reference != nullptr) {
      const auto check = [&](const std::string& key, const std::string&) {
        if (!reference->Has(key))
          throw InputError(path, key,
                           "no such key in config " + reference->source() + " (check the spelling)");
        if (Find(reference->impl_->root, key).IsMap())
          throw InputError(path, key, "is a section of " + reference->source() + ", not a value");
      };
      for (const auto& kv : root) {
        const std::string key = kv.first.as<std::string>();
        if (kv.second.IsMap())
          ForEachLeaf(root, key, check);
        else
          check(key, "");
      }
    }
    Config c;
    c.source_ = path;
    c.impl_->root = root;
    return c;
  }
  if (!base.IsScalar()) throw InputError(path, "base", "expected the path of another config");
  if (depth >= 8) throw InputError(path, "base", "more than 8 configs deep: do the bases name each other?");
  const std::filesystem::path base_path = std::filesystem::path(path).parent_path() / base.as<std::string>();
  Config c = Load(base_path.string(), depth + 1, reference);
  c.source_ = path;
  root.remove("base");
  const auto write = [&](const std::string& key, const std::string& value) {
    if (!c.Has(key))
      throw InputError(path, key, "no such key in its base " + base_path.string() + " (check the spelling)");
    if (Find(c.impl_->root, key).IsMap())
      throw InputError(path, key, "is a section of its base " + base_path.string() + ", not a value");
    c.Override(key, value);
  };
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (kv.second.IsMap())
      ForEachLeaf(root, key, write);
    else
      write(key, YAML::Dump(kv.second));
  }
  return c;
}

Config Config::FromString(const std::string& yaml_text, const std::string& source) {
  Config c;
  c.source_ = source;
  try {
    c.impl_->root = AsMapping(YAML::Load(yaml_text), source);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "", std::string("malformed YAML: ") + e.what());
  }
  return c;
}

void Config::Set(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set", assignment, "expected key=value");
  const std::string key = assignment.substr(0, eq);
  if (!Has(key)) throw InputError("--set", key, "no such key in config " + source_ + " (check the spelling)");
  if (Find(impl_->root, key).IsMap()) throw InputError("--set", key, "is a section, not a value");
  Override(key, assignment.substr(eq + 1));
}

void Config::Set(const std::string& assignment, const Config& schema) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set", assignment, "expected key=value");
  const std::string key = assignment.substr(0, eq);
  if (!Has(key) && !schema.Has(key))
    throw InputError("--set", key,
                     "no such key in config " + source_ +
                         (schema.source() == source_ ? "" : " or " + schema.source()) +
                         " (check the spelling)");
  if (Find(impl_->root, key).IsMap() || Find(schema.impl_->root, key).IsMap())
    throw InputError("--set", key, "is a section, not a value");
  Override(key, assignment.substr(eq + 1));
}

void Config::Override(const std::string& key, const std::string& value) {
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw InputError("--set", key, std::string("cannot parse value: ") + e.what());
  }
  const auto parts = SplitKey(key);
  if (parts.empty())
    throw InputError(source_.empty() ? "--set" : source_, key, "not a key (a name is empty)");
  YAML::Node node = impl_->root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!node[parts[i]].IsMap()) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node child = node[parts[i]];
    node.reset(child);
  }
  node[parts.back()] = parsed;
}

void Config::AddMissing(const Config& defaults, const std::string& section) {
  ForEachLeaf(defaults.impl_->root, section, [this](const std::string& key, const std::string& value) {
    if (!Has(key)) Override(key, value);
  });
}

void Config::CopySection(const Config& from, const std::string& section) {
  ForEachLeaf(from.impl_->root, section,
              [this](const std::string& key, const std::string& value) { Override(key, value); });
}

bool Config::Has(const std::string& key) const { return Find(impl_->root, key).IsDefined(); }

double Config::GetDouble(const std::string& key, double fallback) const {
  return As<double>(impl_->root, key, fallback, source_, "a number");
}
long long Config::GetInt(const std::string& key, long long fallback) const {
  return As<long long>(impl_->root, key, fallback, source_, "an integer");
}
bool Config::GetBool(const std::string& key, bool fallback) const {
  return As<bool>(impl_->root, key, fallback, source_, "true or false");
}
std::string Config::GetString(const std::string& key, const std::string& fallback) const {
  return As<std::string>(impl_->root, key, fallback, source_, "a string");
}
std::vector<double> Config::GetDoubleList(const std::string& key, const std::vector<double>& fallback) const {
  return As<std::vector<double>>(impl_->root, key, fallback, source_, "a list of numbers");
}

std::string Config::ToYaml() const {
  YAML::Emitter out;
  out << impl_->root;
  return out.c_str();
}

}  // namespace o4a
