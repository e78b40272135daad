// Writes the broken inputs the CLI stress cases read (binary legacy .vtk):
//   nan.vtk        Cornell, 5000 points, every 7th with a NaN or Inf coordinate
//   nonormals.vtk  Cornell, 5000 points, no normals
//   triangles.vtk  a triangulated sphere inside the Cornell room (no vertex cells)
//   nocells.vtk    Cornell, 5000 points, no cells at all
// Usage: TestPointGIStressWriteData <directory>
#include "PointGIStressUtilities.h"

#include "vtkCellArray.h"
#include "vtkPolyDataWriter.h"
#include "vtkSphereSource.h"

#include <limits>

namespace
{
bool Write(vtkPolyData* pd, const std::string& path)
{
  vtkNew<vtkPolyDataWriter> w;
  w->SetFileName(path.c_str());
  w->SetFileTypeToBinary();
  w->SetInputData(pd);
  return w->Write() == 1;
}
}

int TestPointGIStressWriteData(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "usage: TestPointGIStressWriteData <directory>\n";
    return EXIT_FAILURE;
  }
  const std::string dir = argv[1];
  bool ok = true;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  vtkSmartPointer<vtkPolyData> a = PointGIStressScene(vtkPointGISceneSource::CORNELL, 5000, 1);
  vtkIdType bad = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); i += 7, ++bad)
  {
    double p[3];
    a->GetPoint(i, p);
    p[i % 3] = (i % 2) ? nan : inf;
    a->GetPoints()->SetPoint(i, p);
  }
  ok = Write(a, dir + "/nan.vtk") && ok;
  std::cout << "nan.vtk: " << bad << " non-finite points of " << a->GetNumberOfPoints() << "\n";

  vtkSmartPointer<vtkPolyData> b = PointGIStressScene(vtkPointGISceneSource::CORNELL, 5000, 1);
  b->GetPointData()->SetNormals(nullptr);
  b->GetPointData()->RemoveArray("Normals");
  ok = Write(b, dir + "/nonormals.vtk") && ok;

  vtkNew<vtkSphereSource> s;
  s->SetCenter(0.0, 1.0, -0.5);
  s->SetRadius(0.5);
  s->SetThetaResolution(64);
  s->SetPhiResolution(64);
  s->Update();
  ok = Write(s->GetOutput(), dir + "/triangles.vtk") && ok;

  vtkSmartPointer<vtkPolyData> c = PointGIStressScene(vtkPointGISceneSource::CORNELL, 5000, 1);
  vtkNew<vtkCellArray> none;
  c->SetVerts(none);
  ok = Write(c, dir + "/nocells.vtk") && ok;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
