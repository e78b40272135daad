#include "vtkPointGISettings.h"

#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace pointgi
{
namespace
{
// The rows of PGI_SETTINGS, with each ParaView property of PGI_SETTING_PROPERTIES.
std::vector<SettingInfo> MakeTable()
{
  std::vector<SettingInfo> rows = {
#define PGI_SETTING_ROW(Name, Type, Default, Min, Max, Choices, Flag, OffFlag, JSONKey, Groups, Doc) \
  { #Name, SettingType::Type, Default, Min, Max, Choices, Flag, OffFlag, "", JSONKey, Groups, Doc },
    PGI_SETTINGS(PGI_SETTING_ROW)
#undef PGI_SETTING_ROW
  };
#define PGI_SETTING_PROPERTY(Name, Prop, CType) rows[static_cast<int>(SettingId::Name)].Property = #Prop;
  PGI_SETTING_PROPERTIES(PGI_SETTING_PROPERTY)
#undef PGI_SETTING_PROPERTY
  return rows;
}
const std::vector<SettingInfo>& Rows()
{
  static const std::vector<SettingInfo> rows = MakeTable();
  return rows;
}

std::vector<std::string> Split(const char* list)
{
  std::vector<std::string> out;
  std::stringstream ss(list ? list : "");
  std::string item;
  while (std::getline(ss, item, ','))
  {
    out.push_back(item);
  }
  return out;
}

const char* TypeName(SettingType t)
{
  switch (t)
  {
    case SettingType::BOOL:
      return "bool";
    case SettingType::INT:
      return "int";
    case SettingType::BIGINT:
      return "bigint";
    case SettingType::DOUBLE:
      return "double";
    case SettingType::ENUM:
      return "enum";
  }
  return "?";
}
}

namespace
{
const std::vector<VectorSettingInfo>& VectorRows()
{
  static const std::vector<VectorSettingInfo> rows = {
#define PGI_VECTOR_ROW(Name, X0, Y0, Z0, Kind, Flag, Prop, JSONKey, Groups, Doc)                  \
  { #Name, { X0, Y0, Z0 }, VectorKind::Kind, Flag, #Prop, JSONKey, Groups, Doc },
    PGI_VECTOR_SETTINGS(PGI_VECTOR_ROW)
#undef PGI_VECTOR_ROW
  };
  return rows;
}

const char* KindName(VectorKind k)
{
  switch (k)
  {
    case VectorKind::POINT:
      return "point";
    case VectorKind::DIRECTION:
      return "direction";
    case VectorKind::COLOR:
      return "color";
  }
  return "?";
}
}

const VectorSettingInfo& GetVectorSettingInfo(VectorSettingId id)
{
  return VectorRows()[static_cast<int>(id)];
}

const VectorSettingInfo* FindVectorSettingInfo(const std::string& name, VectorSettingId* id)
{
  for (int i = 0; i < NumberOfVectorSettings; ++i)
  {
    if (name == VectorRows()[i].Name)
    {
      if (id)
      {
        *id = static_cast<VectorSettingId>(i);
      }
      return &VectorRows()[i];
    }
  }
  return nullptr;
}

bool ValidateVectorSetting(VectorSettingId id, const double value[3], std::string* why)
{
  const VectorSettingInfo& s = GetVectorSettingInfo(id);
  for (int i = 0; i < 3; ++i)
  {
    if (!std::isfinite(value[i]))
    {
      if (why)
      {
        *why = std::string(s.Name) + " needs three finite numbers";
      }
      return false;
    }
    if (s.Kind == VectorKind::COLOR && value[i] < 0.0)
    {
      if (why)
      {
        *why = std::string(s.Name) + " needs non-negative components (a linear RGB colour)";
      }
      return false;
    }
  }
  return true;
}

const SettingInfo& GetSettingInfo(SettingId id)
{
  return Rows()[static_cast<int>(id)];
}

const SettingInfo* FindSettingInfo(const std::string& name, SettingId* id)
{
  for (int i = 0; i < NumberOfSettings; ++i)
  {
    if (name == Rows()[i].Name)
    {
      if (id)
      {
        *id = static_cast<SettingId>(i);
      }
      return &Rows()[i];
    }
  }
  return nullptr;
}

bool ValidateSetting(SettingId id, double& value)
{
  const SettingInfo& s = GetSettingInfo(id);
  if (std::isnan(value) || (PGI_SETTING_REFUSES_BELOW_MIN(id) && value < s.Min) ||
    (PGI_SETTING_REFUSES_INFINITE(id) && !std::isfinite(value)))
  {
    return false;
  }
  double v = std::min(s.Max, std::max(s.Min, value));
  switch (s.Type)
  {
    case SettingType::BOOL:
      v = value != 0.0 ? 1.0 : 0.0;
      break;
    case SettingType::DOUBLE:
      break;
    default:
      v = std::floor(v + 1e-9);
      break;
  }
  if (s.Type == SettingType::INT && *s.Choices)
  {
    // Allowed values only: round down to the largest not above v (or the smallest).
    double best = -1.0, smallest = 1e300;
    for (const std::string& c : Split(s.Choices))
    {
      const double a = std::atof(c.c_str());
      smallest = std::min(smallest, a);
      if (a <= v && a > best)
      {
        best = a;
      }
    }
    v = best >= 0.0 ? best : smallest;
  }
  if (id == SettingId::ISMResolution && v > 0.0 && v < 8.0)
  {
    v = 8.0; // 0 is automatic; a fixed tile is at least 8 texels
  }
  value = v;
  return true;
}

std::string GetSettingChoice(SettingId id, int index)
{
  const std::vector<std::string> c = Split(GetSettingInfo(id).Choices);
  return index >= 0 && index < static_cast<int>(c.size()) ? c[index] : std::string();
}

int GetSettingChoiceIndex(SettingId id, const std::string& name)
{
  const std::vector<std::string> c = Split(GetSettingInfo(id).Choices);
  for (size_t i = 0; i < c.size(); ++i)
  {
    if (c[i] == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

int GetSettingUserChoices(SettingId id)
{
  if (id == SettingId::ToneMapping)
  {
    return PGI_SETTING_USER_CHOICES_ToneMapping;
  }
  return static_cast<int>(Split(GetSettingInfo(id).Choices).size());
}

std::string GetSettingsTableJSON()
{
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < NumberOfSettings; ++i)
  {
    const SettingInfo& s = Rows()[i];
    nlohmann::json r;
    r["name"] = s.Name;
    r["type"] = TypeName(s.Type);
    r["default"] = s.Default;
    r["min"] = s.Min;
    r["max"] = s.Max;
    std::vector<std::string> choices = Split(s.Choices);
    if (s.Type == SettingType::ENUM)
    {
      choices.resize(GetSettingUserChoices(static_cast<SettingId>(i)));
    }
    r["choices"] = choices;
    r["flag"] = s.Flag;
    r["off_flag"] = s.OffFlag;
    r["property"] = s.Property;
    r["json_key"] = s.JSONKey;
    r["groups"] = s.Groups;
    r["doc"] = s.Doc;
    rows.push_back(r);
  }
  for (const VectorSettingInfo& s : VectorRows())
  {
    nlohmann::json r;
    r["name"] = s.Name;
    r["type"] = "vec3";
    r["kind"] = KindName(s.Kind);
    r["default"] = { s.Default[0], s.Default[1], s.Default[2] };
    r["min"] = nullptr;
    r["max"] = nullptr;
    r["choices"] = nlohmann::json::array();
    r["flag"] = s.Flag;
    r["off_flag"] = "";
    r["property"] = s.Property;
    r["json_key"] = s.JSONKey;
    r["groups"] = s.Groups;
    r["doc"] = s.Doc;
    rows.push_back(r);
  }
  return rows.dump(1);
}
}
