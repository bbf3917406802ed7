#include "vtkfxParameterDescription.h"

#include <algorithm> // std::find
#include <cctype>    // std::isdigit
#include <sstream>   // ListDescriptions

namespace vtkfx
{
ParameterDescription Number(
  const char* key, const char* def, const char* help, double min, double max, double slider)
{
  return { key, ParameterType::Number, def, help, min, max, slider, {}, 1 };
}
ParameterDescription Integer(
  const char* key, const char* def, const char* help, double min, double max, double slider)
{
  return { key, ParameterType::Integer, def, help, min, max, slider, {}, 1 };
}
ParameterDescription Flag(const char* key, const char* def, const char* help)
{
  return { key, ParameterType::Flag, def, help, 0, 1, 1, {}, 1 };
}
ParameterDescription Choice(
  const char* key, const char* def, const char* help, std::vector<std::string> choices)
{
  return { key, ParameterType::Choice, def, help, 0, 0, 0, std::move(choices), 1 };
}
ParameterDescription Color(const char* key, const char* def, const char* help)
{
  return { key, ParameterType::Color, def, help, 0, 1, 1, {}, 3 };
}
ParameterDescription Numbers(const char* key, const char* def, const char* help, int components,
  double min, double max, int maxGroups)
{
  return { key, ParameterType::Numbers, def, help, min, max, max, {}, components, maxGroups };
}
ParameterDescription File(const char* key, const char* def, const char* help)
{
  return { key, ParameterType::File, def, help, 0, 0, 0, {}, 1 };
}

//------------------------------------------------------------------------------
bool ParameterDescription::HasValueDefault() const
{
  if (this->Type == ParameterType::Choice)
  {
    return true;
  }
  if (this->Type == ParameterType::Numbers || this->Type == ParameterType::File ||
    this->Default.empty())
  {
    return false;
  }
  try
  {
    if (this->Type == ParameterType::Color)
    {
      ParseVector3(this->Default, this->Key);
    }
    else
    {
      ParseNumber(this->Default, this->Key, -1e300, 1e300);
    }
    return true;
  }
  catch (const UsageError&)
  {
    return false; // words, such as "the actor's colour"
  }
}

std::vector<std::string> Description::SceneIn(const std::string& dataDirectory) const
{
  std::vector<std::string> scene = this->Scene;
  for (std::string& argument : scene)
  {
    for (size_t at = argument.find("{data}"); at != std::string::npos;
         at = argument.find("{data}", at + dataDirectory.size()))
    {
      argument.replace(at, 6, dataDirectory);
    }
  }
  return scene;
}

const ParameterDescription* Description::Find(const std::string& key) const
{
  for (const ParameterDescription& p : this->Parameters)
  {
    if (p.Key == key)
    {
      return &p;
    }
  }
  return nullptr;
}

void CheckParameters(
  const Description& description, const NamedParameters& given, const std::string& option)
{
  std::vector<std::string> keys;
  keys.reserve(description.Parameters.size());
  for (const ParameterDescription& p : description.Parameters)
  {
    keys.push_back(p.Key);
  }
  given.CheckKeys(keys, option + " " + description.Name);
  for (const ParameterDescription& p : description.Parameters)
  {
    const std::string* value = given.Find(p.Key);
    if (!value)
    {
      continue;
    }
    const std::string what = option + " " + description.Name + ":" + p.Key;
    switch (p.Type)
    {
      case ParameterType::Number:
        ParseNumber(*value, what, p.Min, p.Max);
        break;
      case ParameterType::Integer:
        ParseInteger(*value, what, static_cast<int>(p.Min), static_cast<int>(p.Max));
        break;
      case ParameterType::Flag:
        if (*value != "0" && *value != "1")
        {
          throw UsageError(what + ": '" + *value + "' (valid: 0, 1)");
        }
        break;
      case ParameterType::Choice:
        if (std::find(p.Choices.begin(), p.Choices.end(), *value) == p.Choices.end())
        {
          throw UsageError(what + ": '" + *value + "' (valid: " + Join(p.Choices) + ")");
        }
        break;
      case ParameterType::Color:
        ParseVector3(*value, what, 0.0, 1.0);
        break;
      case ParameterType::Numbers:
      {
        const std::vector<double> numbers = ParseNumbers(*value, what, p.Components, p.Min, p.Max);
        const size_t groups = p.Components < 0 ? numbers.size() / -p.Components : 1;
        if (p.MaxGroups > 0 && groups > static_cast<size_t>(p.MaxGroups))
        {
          throw UsageError(what + ": " + std::to_string(groups) + " given, at most " +
            std::to_string(p.MaxGroups));
        }
        break;
      }
      case ParameterType::File:
        if (value->empty())
        {
          throw UsageError(what + ": no file named");
        }
        break;
    }
  }
}

//------------------------------------------------------------------------------
std::string ListDescriptions(
  const std::vector<Description>& effects, const std::vector<Description>& passes)
{
  std::ostringstream out;
  auto list = [&out](const std::vector<Description>& all) {
    for (const Description& d : all)
    {
      out << "  " << d.Name << "    " << d.Summary << "\n";
      for (const ParameterDescription& p : d.Parameters)
      {
        out << "    " << p.Key << "=";
        switch (p.Type)
        {
          case ParameterType::Number:
            out << "X in [" << p.Min << ", " << p.Max << "]";
            break;
          case ParameterType::Integer:
            out << "N in [" << p.Min << ", " << p.Max << "]";
            break;
          case ParameterType::Flag:
            out << "0|1";
            break;
          case ParameterType::Choice:
            out << Join(p.Choices, "|");
            break;
          case ParameterType::Color:
            out << "R,G,B in [0, 1]";
            break;
          case ParameterType::Numbers:
            out << (p.Components < 0 ? "a multiple of " + std::to_string(-p.Components)
                                     : std::to_string(p.Components))
                << " numbers in [" << p.Min << ", " << p.Max << "]";
            if (p.MaxGroups > 0)
            {
              out << ", at most " << p.MaxGroups << " groups";
            }
            break;
          case ParameterType::File:
            out << "FILE";
            break;
        }
        out << " (default " << p.Default << "): " << p.Help << "\n";
      }
    }
  };
  out << "Effects (--effect NAME[:k=v,...], repeatable; applied in the order given):\n";
  list(effects);
  out << "Passes (--pass NAME[:k=v,...]):\n";
  list(passes);
  out << "  (without --pass, translucent geometry goes through VTK's default\n"
         "   vtkOrderIndependentTranslucentPass)\n";
  return out.str();
}

//------------------------------------------------------------------------------
ParameterDescription ParameterDescription::Writes(const char* form) const
{
  ParameterDescription p = *this;
  p.Form = form;
  return p;
}

std::string UsageForm(const ParameterDescription& p)
{
  if (!p.Form.empty())
  {
    return p.Key + "=" + p.Form;
  }
  const bool numeric = !p.Default.empty() &&
    (std::isdigit(static_cast<unsigned char>(p.Default[0])) || p.Default[0] == '-');
  switch (p.Type)
  {
    case ParameterType::Number:
    case ParameterType::Integer:
      return p.Key + "=" + (numeric ? p.Default : "X");
    case ParameterType::Flag:
      return p.Key + "=0|1";
    case ParameterType::Choice:
      return p.Key + "=" + Join(p.Choices, "|");
    case ParameterType::Color:
      return p.Key + "=R,G,B";
    case ParameterType::File:
      return p.Key + "=FILE";
    case ParameterType::Numbers:
      break;
  }
  return p.Key + "=" + (numeric ? p.Default : "X,...");
}

std::string UsageList(const std::vector<Description>& all, const std::string& indent, size_t width)
{
  std::string out;
  for (const Description& d : all)
  {
    std::vector<std::string> pieces; // what may not be broken
    for (size_t i = 0; i < d.Parameters.size(); ++i)
    {
      const std::string form = UsageForm(d.Parameters[i]);
      const bool last = i + 1 == d.Parameters.size();
      std::string piece = (i == 0 ? d.Name + "[:" : std::string()) + form + (last ? "]" : ",");
      pieces.push_back(piece);
    }
    if (pieces.empty())
    {
      pieces.push_back(d.Name);
    }
    std::string line = indent;
    for (const std::string& piece : pieces)
    {
      if (line.size() > indent.size() + 2 && line.size() + piece.size() > width)
      {
        out += line + "\n";
        line = indent + "  ";
      }
      line += piece;
    }
    out += line + "\n";
  }
  return out;
}

//------------------------------------------------------------------------------
double NumberOf(const NamedParameters& p, const std::string& key, double fallback)
{
  const std::string* v = p.Find(key);
  return v ? ParseNumber(*v, key, -1e300, 1e300) : fallback;
}

std::array<double, 3> VectorOf(
  const NamedParameters& p, const std::string& key, std::array<double, 3> fallback)
{
  const std::string* v = p.Find(key);
  return v ? ParseVector3(*v, key) : fallback;
}

std::array<double, 3> VectorOf(
  const NamedParameters& p, const std::string& key, const double fallback[3])
{
  return VectorOf(p, key, std::array<double, 3>{ fallback[0], fallback[1], fallback[2] });
}

std::string ChoiceOf(const NamedParameters& p, const std::string& key, const std::string& fallback)
{
  const std::string* v = p.Find(key);
  return v ? *v : fallback;
}
}
