// GraphML reading with expat (SAX): the subset graphs use — keys, nodes, edges, data.
#include <expat.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <vector>

#include "o4a/core/connectivity_graph.h"
#include "o4a/core/errors.h"

namespace o4a {
namespace {

// The whole text (surrounding blanks aside) is one number: strtod alone reads "abc" as 0.
bool ParseWholeNumber(const std::string& text, double* value) {
  const char* begin = text.c_str();
  char* end = nullptr;
  *value = std::strtod(begin, &end);
  if (end == begin) return false;
  while (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r') ++end;
  return *end == '\0';
}

struct RawEdge {
  std::string source, target;
  std::map<std::string, std::string> data;  // by key id
};

struct Parse {
  std::string path;
  XML_Parser parser = nullptr;
  std::map<std::string, std::string> key_name;  // key id -> attr.name
  bool directed = true;
  std::vector<std::string> node_ids;
  std::map<std::string, std::string> node_frame_text;  // node id -> frame text
  std::vector<RawEdge> edges;
  // Current element state.
  enum class In { kNone, kNode, kEdge } in = In::kNone;
  std::string current_node;
  std::string data_key;
  bool in_data = false;
  std::string text;
  std::string error;

  void Fail(const std::string& message) {
    if (error.empty()) error = "line " + std::to_string(XML_GetCurrentLineNumber(parser)) + ": " + message;
    XML_StopParser(parser, XML_FALSE);
  }
};

std::string LocalName(const char* name) {  // drop a namespace prefix
  const std::string n(name);
  const auto colon = n.rfind(':');
  return colon == std::string::npos ? n : n.substr(colon + 1);
}

std::map<std::string, std::string> Attributes(const char** attrs) {
  std::map<std::string, std::string> out;
  for (int i = 0; attrs[i]; i += 2) out[LocalName(attrs[i])] = attrs[i + 1];
  return out;
}

void XMLCALL Start(void* user, const char* name, const char** attrs) {
  auto& p = *static_cast<Parse*>(user);
  const std::string tag = LocalName(name);
  auto a = Attributes(attrs);
  if (tag == "key") {
    p.key_name[a["id"]] = a.count("attr.name") ? a["attr.name"] : a["id"];
  } else if (tag == "graph") {
    p.directed = a["edgedefault"] != "undirected";
  } else if (tag == "node") {
    if (!a.count("id")) return p.Fail("a node without an id");
    p.in = Parse::In::kNode;
    p.current_node = a["id"];
    p.node_ids.push_back(p.current_node);
  } else if (tag == "edge") {
    if (!a.count("source") || !a.count("target")) return p.Fail("an edge without source or target");
    p.in = Parse::In::kEdge;
    p.edges.push_back({a["source"], a["target"], {}});
  } else if (tag == "data") {
    p.in_data = true;
    p.data_key = a["key"];
    p.text.clear();
  }
}

void XMLCALL End(void* user, const char* name) {
  auto& p = *static_cast<Parse*>(user);
  const std::string tag = LocalName(name);
  if (tag == "data" && p.in_data) {
    p.in_data = false;
    const std::string key = p.key_name.count(p.data_key) ? p.key_name[p.data_key] : p.data_key;
    if (p.in == Parse::In::kNode && key == "frame") p.node_frame_text[p.current_node] = p.text;
    if (p.in == Parse::In::kEdge) p.edges.back().data[key] = p.text;
  } else if (tag == "node" || tag == "edge") {
    p.in = Parse::In::kNone;
  }
}

void XMLCALL Text(void* user, const char* s, int len) {
  auto& p = *static_cast<Parse*>(user);
  if (p.in_data) p.text.append(s, static_cast<std::size_t>(len));
}

}  // namespace

ConnectivityGraph ReadGraphML(const std::string& path, bool* has_chain) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open GraphML for reading");
  Parse p;
  p.path = path;
  p.parser = XML_ParserCreate(nullptr);
  XML_SetUserData(p.parser, &p);
  XML_SetElementHandler(p.parser, Start, End);
  XML_SetCharacterDataHandler(p.parser, Text);
  std::vector<char> buffer(1 << 16);
  bool ok = true;
  while (ok) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto got = in.gcount();
    const bool last = got < static_cast<std::streamsize>(buffer.size());
    if (XML_Parse(p.parser, buffer.data(), static_cast<int>(got), last) == XML_STATUS_ERROR) {
      if (p.error.empty())
        p.error = "line " + std::to_string(XML_GetCurrentLineNumber(p.parser)) + ": " +
                  XML_ErrorString(XML_GetErrorCode(p.parser));
      ok = false;
    }
    if (last) break;
  }
  XML_ParserFree(p.parser);
  if (!p.error.empty()) throw InputError(path, "", "malformed GraphML: " + p.error);
  if (p.node_ids.empty()) throw InputError(path, "node", "the graph has no nodes");

  // Node numbering: by `frame` when every node has one, else document order.
  std::map<std::string, std::int32_t> index;
  const std::int32_t n = static_cast<std::int32_t>(p.node_ids.size());
  const bool by_frame = p.node_frame_text.size() == p.node_ids.size();
  std::vector<char> taken(static_cast<std::size_t>(n), 0);
  for (std::int32_t i = 0; i < n; ++i) {
    const std::string& id = p.node_ids[i];
    std::int32_t k = i;
    if (by_frame) {
      char* end = nullptr;
      const long long f = std::strtoll(p.node_frame_text[id].c_str(), &end, 10);
      if (end == p.node_frame_text[id].c_str() || f < 0 || f >= n)
        throw InputError(path, "node " + id,
                         "frame '" + p.node_frame_text[id] + "' is not in [0, " + std::to_string(n) + ")");
      k = static_cast<std::int32_t>(f);
      if (taken[k]) throw InputError(path, "node " + id, "frame " + std::to_string(k) + " appears twice");
      taken[k] = 1;
    }
    if (!index.emplace(id, k).second) throw InputError(path, "node " + id, "duplicate node id");
  }
  bool chain_seen = false;
  std::vector<GraphEdge> edges;
  edges.reserve(p.edges.size() * (p.directed ? 1 : 2));
  for (const auto& e : p.edges) {
    const auto s = index.find(e.source), t = index.find(e.target);
    if (s == index.end() || t == index.end())
      throw InputError(path, "edge " + e.source + " -> " + e.target, "refers to an unknown node id");
    GraphEdge g;
    g.source = s->second;
    g.target = t->second;
    if (auto w = e.data.find("weight"); w != e.data.end()) {
      double weight = 0.0;
      if (!ParseWholeNumber(w->second, &weight))
        throw InputError(path, "edge " + e.source + " -> " + e.target,
                         "weight '" + w->second + "' is not a number");
      g.weight = static_cast<float>(weight);
      if (!std::isfinite(g.weight) || g.weight < 0)
        throw InputError(path, "edge " + e.source + " -> " + e.target,
                         "weight '" + w->second + "' is not a finite non-negative number");
    } else {
      g.weight = 1.0f;
    }
    if (auto a = e.data.find("action"); a != e.data.end()) {
      double action = 0.0;
      if (!ParseWholeNumber(a->second, &action) || action != std::floor(action) || action < -128 ||
          action > 127)
        throw InputError(path, "edge " + e.source + " -> " + e.target,
                         "action '" + a->second + "' is not a small integer");
      g.action = static_cast<std::int8_t>(action);
    }
    if (auto c = e.data.find("chain"); c != e.data.end()) {
      chain_seen = true;
      g.chain = c->second == "true" || c->second == "1" || c->second == "True";
    }
    edges.push_back(g);
    if (!p.directed) edges.push_back({g.target, g.source, g.weight, g.action, g.chain});
  }
  if (has_chain) *has_chain = chain_seen;
  return ConnectivityGraph(n, std::move(edges));
}

ConnectivityGraph ReadGraphFile(const std::string& path, bool* has_chain) {
  const std::string ext = ".graphml";
  if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0)
    return ReadGraphML(path, has_chain);
  if (has_chain) *has_chain = true;
  return ReadGraphH5(path);
}

}  // namespace o4a
