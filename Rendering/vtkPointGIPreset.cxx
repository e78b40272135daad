#include "vtkPointGIPreset.h"

#include "vtkObjectFactory.h"
#include "vtkPointGIPass.h"

#include <algorithm>
#include <cctype>
#include <string>

vtkStandardNewMacro(vtkPointGIPreset);

namespace
{
// The table (keep the header's documentation in step).
//                                        Bounces VPLs Interleave ISM PullPush ShadowMap
const vtkPointGIPreset::Settings kFast = { 1, 64, 4, 32, 2, 512 };
const vtkPointGIPreset::Settings kBalanced = { 2, 256, 4, 32, 2, 1024 };
const vtkPointGIPreset::Settings kQuality = { 3, 1024, 4, 64, 2, 1024 };
}

//------------------------------------------------------------------------------
bool vtkPointGIPreset::GetSettings(int preset, Settings& s)
{
  switch (preset)
  {
    case FAST:
      s = kFast;
      return true;
    case BALANCED:
      s = kBalanced;
      return true;
    case QUALITY:
      s = kQuality;
      return true;
    default:
      return false;
  }
}

//------------------------------------------------------------------------------
bool vtkPointGIPreset::Apply(vtkPointGIPass* pass, int preset)
{
  Settings s;
  if (!pass || !GetSettings(preset, s))
  {
    return false;
  }
  pass->SetBounces(s.Bounces);
  pass->SetNumberOfVPLs(s.NumberOfVPLs);
  pass->SetInterleave(s.Interleave);
  pass->SetISMResolution(s.ISMResolution);
  pass->SetPullPushIterations(s.PullPushIterations);
  pass->SetShadowMapResolution(s.ShadowMapResolution);
  return true;
}

//------------------------------------------------------------------------------
bool vtkPointGIPreset::Matches(vtkPointGIPass* pass, int preset)
{
  Settings s;
  if (!pass || !GetSettings(preset, s))
  {
    return false;
  }
  return pass->GetBounces() == s.Bounces && pass->GetNumberOfVPLs() == s.NumberOfVPLs &&
    pass->GetInterleave() == s.Interleave && pass->GetISMResolution() == s.ISMResolution &&
    pass->GetPullPushIterations() == s.PullPushIterations &&
    pass->GetShadowMapResolution() == s.ShadowMapResolution;
}

//------------------------------------------------------------------------------
const char* vtkPointGIPreset::GetPresetName(int preset)
{
  switch (preset)
  {
    case CUSTOM:
      return "custom";
    case FAST:
      return "fast";
    case BALANCED:
      return "balanced";
    case QUALITY:
      return "quality";
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
int vtkPointGIPreset::GetPresetFromName(const char* name)
{
  if (!name)
  {
    return -1;
  }
  std::string n(name);
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  for (int p = CUSTOM; p <= QUALITY; ++p)
  {
    if (n == GetPresetName(p))
    {
      return p;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
const char* vtkPointGIPreset::GetPresetNames()
{
  return "fast, balanced, quality, custom";
}

//------------------------------------------------------------------------------
void vtkPointGIPreset::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (int p = FAST; p <= QUALITY; ++p)
  {
    Settings s;
    GetSettings(p, s);
    os << indent << GetPresetName(p) << ": Bounces " << s.Bounces << ", NumberOfVPLs "
       << s.NumberOfVPLs << ", Interleave " << s.Interleave << ", ISMResolution "
       << s.ISMResolution << ", PullPushIterations " << s.PullPushIterations
       << ", ShadowMapResolution " << s.ShadowMapResolution << "\n";
  }
}
