/**
 * @class   vtkPointGIFrameGraph
 * @brief   The frame's stages as a graph of declared reads and writes, and what each keeps.
 *
 * vtkPointGIPass describes its frame as a list of nodes (vtkPointGIPass.cxx,
 * Internals::BuildGraph). A node runs one or more stages (vtkPointGIStagePass);
 * each stage declares, in its Declare(Builder&), the resources it reads and
 * writes by name (writes with a descriptor: sizes, formats, the ISM atlas's
 * tile), the settings-table groups it depends on (vtkPointGISettings.h) and
 * the derived frame values it uses, as Filament's FrameGraph::Builder does. The
 * node adds its policy: whether its outputs are kept between frames, and
 * whether this frame's outputs are transient (progressive frames s > 0 leave
 * frame 0's outputs kept).
 *
 * Every resource carries a content key: a 64-bit hash of the key of the node
 * that wrote it (its stages' declared settings and values, the descriptors)
 * and of the content keys of everything that node read. Imports (the points,
 * the camera's view, each light view) are keyed by their own values. A node
 * whose outputs are kept runs again only when its key differs from the key
 * its kept outputs were made with; otherwise its outputs keep their keys and
 * everything downstream may be kept as well. So "what a cache depends on" is
 * never written by hand: it is what the stages declare they read.
 *
 * Each resource also carries a stand key, the same hash without the
 * progressive sample (Builder::Sample): it says what an image is *of*, so the
 * progressive mean restarts exactly when something other than the sample
 * changed.
 *
 * A read must come from an import or from an earlier node's write, and each
 * resource has one writer: GetErrors() lists every violation (the root pass
 * reports them), and TestPointGIFrameGraph checks both.
 *
 * Adding a stage: its class with Declare() and Render(), and one entry in the
 * root pass's node list.
 */
#ifndef vtkPointGIFrameGraph_h
#define vtkPointGIFrameGraph_h

#include "vtkObject.h"
#include "PointGIRenderingModule.h" // for export macro

#include <cstdint>    // for std::uint64_t
#include <functional> // for std::function
#include <map>        // for std::map
#include <string>     // for std::string
#include <vector>     // for std::vector

class vtkPointGIStagePass;

class POINTGIRENDERING_EXPORT vtkPointGIFrameGraph : public vtkObject
{
public:
  static vtkPointGIFrameGraph* New();
  vtkTypeMacro(vtkPointGIFrameGraph, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// What a stage (or its node) declares for one frame.
  class POINTGIRENDERING_EXPORT Builder
  {
  public:
    /// A resource the stage reads (an import or an earlier node's write).
    void Read(const std::string& resource);
    /// Every resource whose name starts with prefix (the instances "light-gbuffer/0", ...).
    void ReadAll(const std::string& prefix);
    /// A resource the stage writes, with its descriptor (sizes, format, layout).
    void Write(const std::string& resource, const std::vector<double>& descriptor = {});
    /// A value the stage's output depends on (a derived frame value).
    void Key(double value);
    void Key(const double* values, int n);
    void Key(const float* values, int n);
    /// The settings table's groups (PGI_LIGHT_SIDE, ...) the output depends on.
    void Settings(unsigned groups);
    /// The progressive sample: in the key, not in the stand key.
    void Sample(int sample);
    /// Node policy: outputs kept between frames (policy), and whether their storage exists.
    void Retain(bool policy, bool available = true);
    /// Node policy: this frame's outputs are not kept; the kept ones stay for a later frame.
    void Transient(bool transient);
    /**
     * Reads (a name, or a prefix as in ReadAll) the node can follow in part: its
     * Run::Shared key leaves them out, so a node that keeps one output per input
     * (the light side: one range of VPL slots per light view) tells a change of
     * those inputs, each with its own content key, from a change of anything else.
     */
    void Partial(const std::string& prefix);
    /// Which instance of the node this is (the light views).
    int GetInstance() const { return this->Instance; }

  private:
    friend class vtkPointGIFrameGraph;
    int Instance = 0;
    std::vector<std::string> Reads;
    std::vector<std::string> ReadPrefixes;
    std::vector<std::string> PartialPrefixes;
    std::vector<std::pair<std::string, std::vector<double>>> Writes;
    std::vector<double> Keys;
    std::vector<double> Samples;
    bool RetainPolicy = true;
    bool RetainAvailable = true;
    bool IsTransient = false;
    const std::function<void(std::vector<double>&, unsigned)>* SettingsSource = nullptr;
  };

  /// What a node's Execute learns: whether its key and inputs are those of its last recorded run.
  struct Run
  {
    bool Unchanged = false;
    int Instance = 0;
    /// The node's key without its Partial reads (equal to the key when it has none).
    std::uint64_t Shared = 0;
  };

  /**
   * What a node's Execute reports. Cached nodes return Done. Nodes that run
   * every frame (Node::Always) say what became of their outputs: Kept (as they
   * were), Refined (new content, same meaning: a cache filled again), Changed
   * (new content and meaning: another batch of sky directions), Skipped (this
   * run is not recorded: a progressive frame s > 0), Forgotten (the node's
   * record is dropped: the next run sees a change).
   */
  enum class Result
  {
    Done,
    Kept,
    Refined,
    Changed,
    Skipped,
    Forgotten
  };

  struct Node
  {
    std::string Name;
    /// The stages it runs; each declares its reads, writes and keys.
    std::vector<vtkPointGIStagePass*> Stages;
    /// The node's own declarations and policy (may be empty).
    std::function<void(Builder&)> Setup;
    std::function<Result(const Run&)> Execute;
    /// Always nodes: what Execute would report, without running (PlanStandKey); absent: Kept.
    std::function<Result(const Run&)> Plan;
    /// How many instances run this frame (default one).
    std::function<int()> Instances;
    /// Runs every frame (its Execute decides, with Run::Unchanged).
    bool Always = false;
  };

  /// Replaces the node list (once, by the root pass).
  void SetNodes(const std::vector<Node>& nodes);
  /// The source of Builder::Settings (the root pass's settings table).
  void SetSettingsSource(const std::function<void(std::vector<double>&, unsigned)>& source);

  /// An input from outside the graph, keyed by its values (the points, the view, a light view).
  void Import(const std::string& name, const std::vector<double>& values);
  /// Drops this frame's imports (instances that are gone no longer match ReadAll).
  void BeginFrame();

  /// The stand key of a resource after declaring, without running, every node up to its writer.
  std::uint64_t PlanStandKey(const std::string& resource);

  /// Runs the nodes in order, each only where its outputs are not kept.
  void Execute();

  /// Whether the last Execute kept the named node's outputs (every instance) without running it.
  bool WasKept(const std::string& node) const;
  /// Whether the last Execute ran the named node (any instance).
  bool WasRun(const std::string& node) const;
  /// The content key of a resource (0: none yet).
  std::uint64_t GetContentKey(const std::string& resource) const;
  std::uint64_t GetStandKey(const std::string& resource) const;

  /// Forgets every kept output (graphics resources released, data changed).
  void Forget();

  /// Declaration errors of the last Execute: a read with no earlier writer, a resource with two writers.
  const std::vector<std::string>& GetErrors() const { return this->Errors; }

  /// The hash the keys use (64-bit FNV-1a over the values' bytes, then mixed).
  static std::uint64_t Hash(std::uint64_t seed, const void* data, size_t bytes);

protected:
  vtkPointGIFrameGraph();
  ~vtkPointGIFrameGraph() override;

private:
  vtkPointGIFrameGraph(const vtkPointGIFrameGraph&) = delete;
  void operator=(const vtkPointGIFrameGraph&) = delete;

  struct Version
  {
    std::uint64_t Key = 0;
    std::uint64_t Stand = 0;
  };
  struct Record
  {
    bool Valid = false;
    std::uint64_t Key = 0;
    std::map<std::string, Version> Outputs;
  };
  struct Planned
  {
    Builder B;
    std::vector<std::string> Reads; ///< external reads, prefixes expanded
    std::uint64_t Key = 0;
    std::uint64_t Stand = 0;
    std::uint64_t Shared = 0; ///< the key without the Partial reads
  };
  Planned Declare(const Node& node, int instance, const std::map<std::string, Version>& available);
  int InstancesOf(const Node& node) const;
  /// Execute (run) or PlanStandKey (plan: nothing runs or changes; stops after the writer of stopAt).
  std::uint64_t Walk(bool run, const std::string& stopAt);

  std::vector<Node> Nodes;
  std::function<void(std::vector<double>&, unsigned)> SettingsSource;
  std::map<std::string, Version> Imports;
  std::map<std::string, Version> Resources; ///< content keys, kept across frames
  std::map<std::string, Record> Records;    ///< per node instance ("name#k")
  std::map<std::string, int> LastRan;       ///< node -> instances run in the last Execute
  std::map<std::string, int> LastKept;      ///< node -> instances kept in the last Execute
  std::vector<std::string> Errors;
  std::uint64_t Counter = 0;
};

#endif
