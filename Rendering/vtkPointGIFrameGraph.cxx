#include "vtkPointGIFrameGraph.h"

#include "vtkObjectFactory.h"
#include "vtkPointGIFaults.h"
#include "vtkPointGIStagePass.h"

#include <algorithm>
#include <cstring>
#include <set>

vtkStandardNewMacro(vtkPointGIFrameGraph);

namespace
{
std::uint64_t HashString(std::uint64_t seed, const std::string& s)
{
  return vtkPointGIFrameGraph::Hash(seed, s.data(), s.size());
}

std::uint64_t HashValues(std::uint64_t seed, const std::vector<double>& v)
{
  const size_t n = v.size();
  seed = vtkPointGIFrameGraph::Hash(seed, &n, sizeof(n));
  return v.empty() ? seed : vtkPointGIFrameGraph::Hash(seed, v.data(), v.size() * sizeof(double));
}

std::uint64_t HashCount(std::uint64_t seed, std::uint64_t c)
{
  return vtkPointGIFrameGraph::Hash(seed, &c, sizeof(c));
}

bool Contains(const std::vector<std::pair<std::string, std::vector<double>>>& writes, const std::string& name)
{
  return std::any_of(writes.begin(), writes.end(), [&](const auto& w) { return w.first == name; });
}
}

//------------------------------------------------------------------------------
void vtkPointGIFrameGraph::Builder::Read(const std::string& resource)
{
  this->Reads.push_back(resource);
}

void vtkPointGIFrameGraph::Builder::ReadAll(const std::string& prefix)
{
  this->ReadPrefixes.push_back(prefix);
}

void vtkPointGIFrameGraph::Builder::Write(const std::string& resource, const std::vector<double>& descriptor)
{
  this->Writes.emplace_back(resource, descriptor);
}

void vtkPointGIFrameGraph::Builder::Key(double value)
{
  this->Keys.push_back(value);
}

void vtkPointGIFrameGraph::Builder::Key(const double* values, int n)
{
  this->Keys.insert(this->Keys.end(), values, values + n);
}

void vtkPointGIFrameGraph::Builder::Key(const float* values, int n)
{
  this->Keys.insert(this->Keys.end(), values, values + n);
}

void vtkPointGIFrameGraph::Builder::Settings(unsigned groups)
{
  this->Keys.push_back(static_cast<double>(groups));
  if (this->SettingsSource && *this->SettingsSource)
  {
    (*this->SettingsSource)(this->Keys, groups);
  }
}

void vtkPointGIFrameGraph::Builder::Sample(int sample)
{
  this->Samples.push_back(static_cast<double>(sample));
}

void vtkPointGIFrameGraph::Builder::Retain(bool policy, bool available)
{
  this->RetainPolicy = policy;
  this->RetainAvailable = available;
}

void vtkPointGIFrameGraph::Builder::Transient(bool transient)
{
  this->IsTransient = transient;
}

void vtkPointGIFrameGraph::Builder::Partial(const std::string& prefix)
{
  this->PartialPrefixes.push_back(prefix);
}

//------------------------------------------------------------------------------
vtkPointGIFrameGraph::vtkPointGIFrameGraph() = default;
vtkPointGIFrameGraph::~vtkPointGIFrameGraph() = default;

//------------------------------------------------------------------------------
std::uint64_t vtkPointGIFrameGraph::Hash(std::uint64_t seed, const void* data, size_t bytes)
{
  // FNV-1a, then a splitmix64 finaliser so that nearby seeds spread.
  std::uint64_t h = seed ^ 0xcbf29ce484222325ull;
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < bytes; ++i)
  {
    h ^= p[i];
    h *= 0x100000001b3ull;
  }
  h += 0x9e3779b97f4a7c15ull;
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

//------------------------------------------------------------------------------
void vtkPointGIFrameGraph::SetNodes(const std::vector<Node>& nodes)
{
  this->Nodes = nodes;
  this->Forget();
}

void vtkPointGIFrameGraph::SetSettingsSource(
  const std::function<void(std::vector<double>&, unsigned)>& source)
{
  this->SettingsSource = source;
}

void vtkPointGIFrameGraph::BeginFrame()
{
  this->Imports.clear();
}

void vtkPointGIFrameGraph::Import(const std::string& name, const std::vector<double>& values)
{
  const std::uint64_t k = HashValues(HashString(0, name), values);
  this->Imports[name] = Version{ k, k };
}

void vtkPointGIFrameGraph::Forget()
{
  this->Records.clear();
  this->Resources.clear();
}

int vtkPointGIFrameGraph::InstancesOf(const Node& node) const
{
  return node.Instances ? std::max(0, node.Instances()) : 1;
}

//------------------------------------------------------------------------------
vtkPointGIFrameGraph::Planned vtkPointGIFrameGraph::Declare(
  const Node& node, int instance, const std::map<std::string, Version>& available)
{
  Planned p;
  p.B.Instance = instance;
  p.B.SettingsSource = &this->SettingsSource;
  for (vtkPointGIStagePass* stage : node.Stages)
  {
    stage->Declare(p.B);
  }
  if (node.Setup)
  {
    node.Setup(p.B);
  }
  // External reads: what the node's own stages do not write, each once, in a fixed order.
  std::set<std::string> reads;
  for (const std::string& r : p.B.Reads)
  {
    if (!Contains(p.B.Writes, r))
    {
      reads.insert(r);
    }
  }
  for (const std::string& prefix : p.B.ReadPrefixes)
  {
    for (const auto& a : available)
    {
      if (a.first.compare(0, prefix.size(), prefix) == 0 && !Contains(p.B.Writes, a.first))
      {
        reads.insert(a.first);
      }
    }
  }
  p.Reads.assign(reads.begin(), reads.end());
  std::uint64_t key = HashValues(HashString(0, node.Name), p.B.Keys);
  std::uint64_t stand = key;
  key = HashValues(key, p.B.Samples);
  key = HashCount(key, static_cast<std::uint64_t>(instance));
  stand = HashCount(stand, static_cast<std::uint64_t>(instance));
  std::uint64_t shared = key;
  // PGI_FAULT_GRAPH_READS: a planted fault (vtkPointGIFaults.h): what a node reads is left
  // out of its key, so a node keeps its outputs when only its inputs changed.
  const bool fault = vtkPointGIFaultActive("graph-reads");
  for (const std::string& r : p.Reads)
  {
    auto it = available.find(r);
    if (it == available.end())
    {
      this->Errors.push_back(
        "node '" + node.Name + "' reads '" + r + "', which no import or earlier node writes");
      continue;
    }
    if (!fault)
    {
      key = HashCount(HashString(key, r), it->second.Key);
      stand = HashCount(HashString(stand, r), it->second.Stand);
      const bool partial = std::any_of(p.B.PartialPrefixes.begin(), p.B.PartialPrefixes.end(),
        [&r](const std::string& prefix) { return r.compare(0, prefix.size(), prefix) == 0; });
      if (!partial)
      {
        shared = HashCount(HashString(shared, r), it->second.Key);
      }
    }
  }
  for (const auto& w : p.B.Writes)
  {
    key = HashValues(HashString(key, w.first), w.second);
    stand = HashValues(HashString(stand, w.first), w.second);
    shared = HashValues(HashString(shared, w.first), w.second);
  }
  p.Key = key;
  p.Shared = shared;
  p.Stand = stand;
  return p;
}

//------------------------------------------------------------------------------
std::uint64_t vtkPointGIFrameGraph::Walk(bool run, const std::string& stopAt)
{
  if (run)
  {
    this->Errors.clear();
    this->LastRan.clear();
    this->LastKept.clear();
  }
  std::map<std::string, Version> available = this->Imports;
  std::map<std::string, Version> planned; // planning works on a copy of the content keys
  if (!run)
  {
    planned = this->Resources;
  }
  std::map<std::string, Version>& resources = run ? this->Resources : planned;
  std::map<std::string, Record> plannedRecords;
  std::map<std::string, std::string> writers;
  std::uint64_t counter = this->Counter;
  for (const Node& node : this->Nodes)
  {
    const int n = this->InstancesOf(node);
    bool wrote = false;
    for (int k = 0; k < n; ++k)
    {
      const std::string id = node.Name + "#" + std::to_string(k);
      Planned p = this->Declare(node, k, available);
      for (const auto& w : p.B.Writes)
      {
        auto it = writers.find(w.first);
        if (run && it != writers.end() && it->second != id)
        {
          this->Errors.push_back("resource '" + w.first + "' is written by '" + it->second +
            "' and by '" + id + "'");
        }
        writers[w.first] = id;
        wrote = wrote || w.first == stopAt;
      }
      Record& rec = run ? this->Records[id] : plannedRecords[id];
      if (!run && !rec.Valid && this->Records.count(id))
      {
        rec = this->Records[id];
      }
      const bool unchanged = rec.Valid && rec.Key == p.Key;
      const bool retain = p.B.RetainPolicy && !p.B.IsTransient;
      if (!node.Always && unchanged && p.B.RetainPolicy && p.B.RetainAvailable)
      {
        for (const auto& w : p.B.Writes)
        {
          auto o = rec.Outputs.find(w.first);
          const Version v = o != rec.Outputs.end()
            ? o->second
            : Version{ HashString(p.Key, w.first), HashString(p.Stand, w.first) };
          available[w.first] = v;
          resources[w.first] = v;
        }
        if (run)
        {
          ++this->LastKept[node.Name];
        }
        continue;
      }
      Run info;
      info.Unchanged = unchanged;
      info.Instance = k;
      info.Shared = p.Shared;
      Result result = Result::Done;
      if (run)
      {
        ++this->LastRan[node.Name];
        result = node.Execute ? node.Execute(info) : Result::Done;
      }
      else if (node.Always)
      {
        result = node.Plan ? node.Plan(info) : Result::Kept;
      }
      ++counter;
      if (node.Always && result == Result::Done)
      {
        result = Result::Changed;
      }
      std::map<std::string, Version> outputs;
      for (const auto& w : p.B.Writes)
      {
        const Version fresh{ HashValues(HashString(p.Key, w.first), w.second),
          HashValues(HashString(p.Stand, w.first), w.second) };
        const Version counted{ HashCount(fresh.Key, counter), fresh.Stand };
        auto prior = resources.find(w.first);
        const bool hasPrior = prior != resources.end();
        Version v = fresh;
        switch (result)
        {
          case Result::Done:
            v = retain ? fresh : counted;
            break;
          case Result::Kept:
          case Result::Skipped:
          case Result::Forgotten:
            v = hasPrior ? prior->second : fresh;
            break;
          case Result::Refined:
            v = Version{ counted.Key, hasPrior ? prior->second.Stand : fresh.Stand };
            break;
          case Result::Changed:
            v = Version{ counted.Key, HashCount(fresh.Stand, counter) };
            break;
        }
        available[w.first] = v;
        resources[w.first] = v;
        outputs[w.first] = v;
      }
      switch (result)
      {
        case Result::Done:
          if (!p.B.IsTransient)
          {
            rec.Valid = p.B.RetainPolicy;
            rec.Key = p.Key;
            rec.Outputs = outputs;
          }
          break;
        case Result::Kept:
        case Result::Refined:
        case Result::Changed:
          rec.Valid = true;
          rec.Key = p.Key;
          rec.Outputs = outputs;
          break;
        case Result::Skipped:
          break;
        case Result::Forgotten:
          rec.Valid = false;
          break;
      }
    }
    if (!run && wrote)
    {
      auto it = available.find(stopAt);
      return it == available.end() ? 0 : it->second.Stand;
    }
  }
  if (run)
  {
    this->Counter = counter;
  }
  auto it = available.find(stopAt);
  return it == available.end() ? 0 : it->second.Stand;
}

//------------------------------------------------------------------------------
std::uint64_t vtkPointGIFrameGraph::PlanStandKey(const std::string& resource)
{
  return this->Walk(false, resource);
}

void vtkPointGIFrameGraph::Execute()
{
  this->Walk(true, std::string());
}

//------------------------------------------------------------------------------
bool vtkPointGIFrameGraph::WasKept(const std::string& node) const
{
  return this->LastKept.count(node) > 0 && this->LastRan.count(node) == 0;
}

bool vtkPointGIFrameGraph::WasRun(const std::string& node) const
{
  return this->LastRan.count(node) > 0;
}

std::uint64_t vtkPointGIFrameGraph::GetContentKey(const std::string& resource) const
{
  auto it = this->Resources.find(resource);
  return it == this->Resources.end() ? 0 : it->second.Key;
}

std::uint64_t vtkPointGIFrameGraph::GetStandKey(const std::string& resource) const
{
  auto it = this->Resources.find(resource);
  return it == this->Resources.end() ? 0 : it->second.Stand;
}

//------------------------------------------------------------------------------
void vtkPointGIFrameGraph::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const std::vector<std::string> errors = this->Errors; // Declare below may add to them
  os << indent << "Nodes: " << this->Nodes.size() << "\n";
  std::map<std::string, Version> available = this->Imports;
  for (const auto& i : this->Imports)
  {
    os << indent.GetNextIndent() << "import " << i.first << "\n";
  }
  for (const Node& node : this->Nodes)
  {
    const int n = this->InstancesOf(node);
    for (int k = 0; k < n; ++k)
    {
      Planned p = this->Declare(node, k, available);
      os << indent.GetNextIndent() << node.Name << (n > 1 ? "#" + std::to_string(k) : "")
         << (node.Always ? " (every frame)" : p.B.RetainPolicy ? " (kept)" : " (not kept)")
         << " ran " << (this->LastRan.count(node.Name) ? this->LastRan.at(node.Name) : 0)
         << " kept " << (this->LastKept.count(node.Name) ? this->LastKept.at(node.Name) : 0)
         << "\n";
      for (const std::string& r : p.Reads)
      {
        os << indent.GetNextIndent().GetNextIndent() << "reads " << r << "\n";
      }
      for (const auto& w : p.B.Writes)
      {
        os << indent.GetNextIndent().GetNextIndent() << "writes " << w.first;
        for (size_t d = 0; d < w.second.size(); ++d)
        {
          os << (d ? " " : " [") << w.second[d] << (d + 1 == w.second.size() ? "]" : "");
        }
        os << "\n";
        available[w.first] = Version{ 1, 1 };
      }
    }
  }
  this->Errors = errors;
  for (const std::string& e : this->Errors)
  {
    os << indent << "Error: " << e << "\n";
  }
}
