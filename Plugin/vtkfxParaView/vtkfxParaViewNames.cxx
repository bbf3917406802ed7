#include "vtkfxParaViewNames.h"

#include "vtkfxDescriptions.h"

#include <algorithm> // std::find
#include <cctype>    // std::toupper

namespace vtkfx
{
namespace
{
// "back-diffuse" -> {"back", "diffuse"}
std::vector<std::string> Words(const std::string& name)
{
  std::vector<std::string> words(1);
  for (char c : name)
  {
    if (c == '-')
    {
      words.emplace_back();
    }
    else
    {
      words.back() += c;
    }
  }
  return words;
}

std::string Capitalized(std::string word)
{
  if (!word.empty())
  {
    word[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(word[0])));
  }
  return word;
}

std::string Pascal(const std::string& name)
{
  std::string out;
  for (const std::string& w : Words(name))
  {
    out += Capitalized(w);
  }
  return out;
}

std::string Spaced(const std::string& name)
{
  std::string out;
  for (const std::string& w : Words(name))
  {
    out += (out.empty() ? "" : " ") + Capitalized(w);
  }
  return out;
}

// choices that need a pass on the renderer, which ParaView's view does not install
bool NeedsViewPass(const std::string& effect, const std::string& key, const std::string& choice)
{
  return effect == "toon" && key == "outline-method" && choice == "screen";
}
}

ParaViewKind ParaViewKindOf(const ParameterDescription& p)
{
  const bool valued = p.HasValueDefault() || ParaViewUnsetByNegative(p);
  switch (p.Type)
  {
    case ParameterType::Number:
      return valued ? ParaViewKind::Number : ParaViewKind::Text;
    case ParameterType::Integer:
      return valued ? ParaViewKind::Integer : ParaViewKind::Text;
    case ParameterType::Flag:
      return p.HasValueDefault() ? ParaViewKind::Flag : ParaViewKind::Text;
    case ParameterType::Choice:
      return ParaViewKind::Choice;
    case ParameterType::Color:
      return valued ? ParaViewKind::Color : ParaViewKind::Text;
    case ParameterType::Numbers:
    {
      // a fixed count of 3 or 4 numbers with a default in numbers: a vector property
      const bool numbers =
        !p.Default.empty() && p.Default.find_first_not_of("0123456789.,-+e") == std::string::npos;
      return numbers && (p.Components == 3 || p.Components == 4) ? ParaViewKind::Vector
                                                                 : ParaViewKind::Text;
    }
    case ParameterType::File:
      return ParaViewKind::File;
  }
  return ParaViewKind::Text;
}

bool ParaViewUnsetByNegative(const ParameterDescription& p)
{
  const bool numeric = p.Type == ParameterType::Number || p.Type == ParameterType::Integer ||
    p.Type == ParameterType::Color;
  return numeric && !p.HasValueDefault() && p.Min >= 0;
}

bool ParaViewCarries(const std::string& effect)
{
  return !effect.empty();
}

const std::vector<std::string>& ParaViewCompositeRepresentations()
{
  static const std::vector<std::string> composites{ "GeometryRepresentation",
    "UnstructuredGridRepresentation", "UniformGridRepresentation", "StructuredGridRepresentation" };
  return composites;
}

std::string ParaViewRepresentationType(const std::string& effect)
{
  return "vtkfx " + Spaced(effect);
}

std::string ParaViewSubProxyName(const std::string& effect)
{
  return "vtkfx" + Pascal(effect);
}

std::string ParaViewProxyName(const std::string& effect)
{
  return "vtkfx" + Pascal(effect) + "Representation";
}

std::string ParaViewPropertyName(const std::string& effect, const std::string& key)
{
  return Pascal(effect) + Pascal(key);
}

std::string ParaViewPropertyLabel(const std::string& key)
{
  return Spaced(key);
}

std::vector<std::string> ParaViewChoices(const std::string& effect, const ParameterDescription& p)
{
  std::vector<std::string> offered;
  for (const std::string& choice : p.Choices)
  {
    if (!NeedsViewPass(effect, p.Key, choice))
    {
      offered.push_back(choice);
    }
  }
  return offered;
}

std::string ParaViewDefaultChoice(const std::string& effect, const ParameterDescription& p)
{
  const std::vector<std::string> offered = ParaViewChoices(effect, p);
  if (std::find(offered.begin(), offered.end(), p.Default) != offered.end() || offered.empty())
  {
    return p.Default;
  }
  return offered.front();
}
}
