// vtkPointGIFrameGraph on its own (no OpenGL): a node keeps its outputs exactly while
// what it declares (its reads' content keys, its keys, its descriptors) is unchanged;
// transient runs leave the kept outputs; stand keys ignore the progressive sample;
// every-frame nodes learn whether their inputs changed; declaration errors are reported.
#include "vtkNew.h"
#include "vtkPointGIFrameGraph.h"
#include "vtkPointGIStagePass.h"

#include <iostream>
#include <map>
#include <sstream>
#include <string>

namespace
{
int failures = 0;
void Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAIL: " << what << "\n";
    ++failures;
  }
}

// A stage whose declaration is set by the test: it reads `in`, writes `out` and keys on *value.
class TestStage : public vtkPointGIStagePass
{
public:
  static TestStage* New()
  {
    TestStage* s = new TestStage;
    s->InitializeObjectBase();
    return s;
  }
  vtkTypeMacro(TestStage, vtkPointGIStagePass);
  const char* GetStageName() const override { return "test"; }
  void Declare(vtkPointGIFrameGraph::Builder& b) override
  {
    for (const std::string& r : this->In)
    {
      b.Read(r);
    }
    b.Key(*this->Value);
    b.Sample(*this->SampleIndex);
    b.Write(this->Out, { *this->Size });
  }
  void Render(const vtkRenderState*) override {}
  std::vector<std::string> In;
  std::string Out;
  const double* Value = nullptr;
  const int* SampleIndex = nullptr;
  const double* Size = nullptr;
};

using Graph = vtkPointGIFrameGraph;
}

int TestPointGIFrameGraph(int, char*[])
{
  std::map<std::string, int> runs;
  double valueA = 1.0, valueB = 2.0, valueC = 3.0, size = 64.0;
  int sample = 0;
  bool retainB = true;
  bool alwaysChanged = false;
  bool alwaysRefined = false;
  bool lastAlwaysUnchanged = false;

  vtkNew<TestStage> a, b, c;
  a->In = { "input" };
  a->Out = "a";
  a->Value = &valueA;
  b->In = { "a" };
  b->Out = "b";
  b->Value = &valueB;
  c->In = { "b", "e" };
  c->Out = "c";
  c->Value = &valueC;
  for (TestStage* s : { a.Get(), b.Get(), c.Get() })
  {
    s->SampleIndex = &sample;
    s->Size = &size;
  }

  auto node = [&](const std::string& name, vtkPointGIStagePass* stage) {
    Graph::Node n;
    n.Name = name;
    n.Stages = { stage };
    n.Execute = [&runs, name](const Graph::Run&) {
      ++runs[name];
      return Graph::Result::Done;
    };
    return n;
  };
  std::vector<Graph::Node> nodes;
  nodes.push_back(node("A", a));
  Graph::Node nb = node("B", b);
  nb.Setup = [&](Graph::Builder& bb) {
    bb.Retain(retainB);
    bb.Transient(sample > 0);
  };
  nodes.push_back(nb);
  // An every-frame node: reads b, writes e; reports Kept, Refined or Changed.
  Graph::Node e;
  e.Name = "E";
  e.Always = true;
  e.Setup = [](Graph::Builder& bb) {
    bb.Read("b");
    bb.Write("e");
  };
  e.Execute = [&](const Graph::Run& run) {
    ++runs["E"];
    lastAlwaysUnchanged = run.Unchanged;
    return alwaysChanged ? Graph::Result::Changed
                         : (alwaysRefined ? Graph::Result::Refined : Graph::Result::Kept);
  };
  nodes.push_back(e);
  nodes.push_back(node("C", c));
  // Instances: three light views; the consumer reads them all.
  std::vector<double> lights = { 10.0, 20.0, 30.0 };
  Graph::Node l;
  l.Name = "L";
  l.Instances = [] { return 3; };
  l.Setup = [](Graph::Builder& bb) {
    const std::string k = std::to_string(bb.GetInstance());
    bb.Read("light/" + k);
    bb.Write("L/" + k);
  };
  l.Execute = [&runs](const Graph::Run& run) {
    ++runs["L" + std::to_string(run.Instance)];
    return Graph::Result::Done;
  };
  nodes.push_back(l);
  Graph::Node m;
  m.Name = "M";
  m.Setup = [](Graph::Builder& bb) {
    bb.ReadAll("L/");
    bb.Write("m");
  };
  m.Execute = [&runs](const Graph::Run&) {
    ++runs["M"];
    return Graph::Result::Done;
  };
  nodes.push_back(m);

  vtkNew<Graph> g;
  g->SetNodes(nodes);
  std::vector<double> input = { 1.0, 2.0 };
  auto frame = [&]() {
    runs.clear();
    g->BeginFrame();
    g->Import("input", input);
    for (int k = 0; k < 3; ++k)
    {
      g->Import("light/" + std::to_string(k), { lights[static_cast<size_t>(k)] });
    }
    g->Execute();
  };
  auto ran = [&](const std::string& n) { return runs.count(n) ? runs[n] : 0; };

  // 1. First frame: everything runs once.
  frame();
  for (const char* n : { "A", "B", "E", "C", "L0", "L1", "L2", "M" })
  {
    Check(ran(n) == 1, std::string("first frame runs ") + n);
  }
  Check(g->GetErrors().empty(), "no declaration errors");
  const std::uint64_t c0 = g->GetContentKey("c");
  const std::uint64_t stand0 = g->GetStandKey("c");

  // 2. Nothing changed: every cached node is kept; the every-frame node runs, unchanged.
  frame();
  Check(ran("A") == 0 && ran("B") == 0 && ran("C") == 0 && ran("M") == 0, "unchanged frame keeps all");
  Check(g->WasKept("A") && g->WasKept("C") && !g->WasRun("C"), "WasKept / WasRun");
  Check(ran("E") == 1 && lastAlwaysUnchanged, "every-frame node told its inputs stand");
  Check(g->GetContentKey("c") == c0, "kept output keeps its content key");

  // 3. An import changes: its readers and everything downstream run again.
  input[1] = 2.5;
  frame();
  Check(ran("A") == 1 && ran("B") == 1 && ran("C") == 1, "changed import reruns the chain");
  Check(ran("E") == 1 && !lastAlwaysUnchanged, "every-frame node told its inputs changed");
  Check(ran("L0") == 0 && ran("M") == 0, "nodes that do not read it are kept");
  Check(g->GetContentKey("c") != c0 && g->GetStandKey("c") != stand0, "new content and stand keys");

  // 4. A key of B changes: B and its readers run, A is kept.
  valueB = 2.25;
  frame();
  Check(ran("A") == 0 && ran("B") == 1 && ran("C") == 1, "changed key reruns the node and below");

  // 5. A descriptor (the output's size) changes: every writer with it runs again.
  size = 128.0;
  frame();
  Check(ran("A") == 1 && ran("B") == 1 && ran("C") == 1, "changed descriptor reruns");

  // 6. One light view changes: only its instance and the node that reads all of them.
  lights[1] = 21.0;
  frame();
  Check(ran("L0") == 0 && ran("L1") == 1 && ran("L2") == 0 && ran("M") == 1,
    "one instance's import reruns that instance only");

  // 7. Transient runs (progressive sample 1): B runs, its kept outputs stay for sample 0.
  frame();
  const std::uint64_t b0 = g->GetContentKey("b");
  const std::uint64_t cStand = g->GetStandKey("c");
  const std::uint64_t planned = g->PlanStandKey("c");
  Check(planned == cStand, "planned stand key equals the executed one");
  sample = 1;
  Check(g->PlanStandKey("c") == cStand, "the stand key ignores the sample (planned)");
  frame();
  Check(ran("A") == 1 && ran("B") == 1 && ran("C") == 1, "sample 1 reruns what declares the sample");
  Check(g->GetContentKey("b") != b0, "a transient output has its own content key");
  Check(g->GetStandKey("c") == cStand, "the stand key ignores the sample");
  sample = 0;
  frame();
  Check(ran("B") == 0, "after a transient run, sample 0's kept outputs are reused");
  Check(g->GetContentKey("b") == b0, "... with their own content key");
  Check(ran("C") == 1, "... and a reader that last ran with sample 1 runs again");

  // 8. A node that does not keep its outputs runs every frame, and so do its readers.
  retainB = false;
  frame();
  frame();
  Check(ran("B") == 1 && ran("C") == 1 && ran("A") == 0, "not kept: runs every frame");
  retainB = true;
  frame();

  // 9. Every-frame results: Refined changes the content key only, Changed the stand key too.
  frame();
  const std::uint64_t eKey = g->GetContentKey("e"), eStand = g->GetStandKey("e");
  alwaysRefined = true;
  frame();
  Check(g->GetContentKey("e") != eKey && g->GetStandKey("e") == eStand, "Refined: same stand key");
  Check(ran("C") == 1, "Refined: readers run again");
  alwaysRefined = false;
  alwaysChanged = true;
  frame();
  Check(g->GetStandKey("e") != eStand, "Changed: new stand key");
  alwaysChanged = false;

  // 10. Forget: everything runs again.
  g->Forget();
  frame();
  Check(ran("A") == 1 && ran("C") == 1 && ran("L0") == 1, "Forget reruns everything");

  // 11. Declaration errors: a read nobody writes, a resource with two writers.
  vtkNew<TestStage> bad;
  bad->In = { "nowhere" };
  bad->Out = "a"; // A writes it too
  bad->Value = &valueA;
  bad->SampleIndex = &sample;
  bad->Size = &size;
  nodes.push_back(node("Bad", bad));
  g->SetNodes(nodes);
  frame();
  bool unknown = false, twice = false;
  for (const std::string& err : g->GetErrors())
  {
    unknown = unknown || err.find("'nowhere'") != std::string::npos;
    twice = twice || err.find("'a' is written by") != std::string::npos;
  }
  Check(unknown, "a read with no writer is reported");
  Check(twice, "a resource with two writers is reported");
  std::ostringstream os;
  g->Print(os);
  Check(os.str().find("reads nowhere") != std::string::npos, "PrintSelf lists the reads");

  if (failures)
  {
    std::cerr << failures << " check(s) failed\n";
    return 1;
  }
  std::cout << "frame graph: all checks passed\n";
  return 0;
}
