// Each effect's description (vtkfxDescriptions.h) against its class: what the
// front ends say of a parameter (its default, its range, its choices) must be
// what the class does. The class is read through PrintSelf, which prints every
// parameter, so no getter is named here and a new effect is checked by being
// described.
#include "vtkFXEffect.h"
#include "vtkfxDescriptions.h"

#include <vtkNew.h>
#include <vtkProperty.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>

namespace
{
using vtkfx::Description;
using vtkfx::NamedParameters;
using vtkfx::ParameterDescription;
using vtkfx::ParameterType;

// The parameters an effect prints, without what differs between two objects
// of equal parameters (addresses, times, reference counts).
std::string Printed(vtkFXEffect* effect)
{
  std::ostringstream out;
  effect->PrintSelf(out, vtkIndent());
  std::string text;
  std::istringstream lines(out.str());
  std::string line;
  static const std::regex variable("Modified Time|Reference Count|Debug:|Registered Events");
  static const std::regex address("0x[0-9a-f]+");
  while (std::getline(lines, line))
  {
    if (!std::regex_search(line, variable))
    {
      text += std::regex_replace(line, address, "ADDRESS") + "\n";
    }
  }
  return text;
}

// The effect the description makes from "NAME:k=v,..." for an actor of the
// default property; the parameters are checked first, as every front end does.
vtkSmartPointer<vtkFXEffect> Make(const Description& d, const std::string& parameters)
{
  const NamedParameters given =
    NamedParameters::Parse(d.Name + (parameters.empty() ? "" : ":" + parameters), "--effect");
  vtkfx::CheckParameters(d, given, "--effect");
  vtkNew<vtkProperty> front;
  return d.Make(given, front);
}

std::string Number(double value)
{
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

// Parameters whose value is checked against another's: the value to give
// with them so that the extreme is valid.
std::string Companions(const Description& d, const ParameterDescription& p)
{
  if (d.Name == "toon" && p.Key == "outline-width")
  {
    return ",outline-units=world"; // in pixels at most 256 (the pass's and hull's limit)
  }
  if (d.Name == "cutaway" && p.Key == "space")
  {
    return ",plane=1,0,0,0"; // the space of the cutters given with it
  }
  return "";
}

// Choices that act outside the effect, with the reason.
bool SameEffectByDesign(
  const Description& d, const ParameterDescription& p, const std::string& a, const std::string& b)
{
  // screen: the scene's outline pass draws the outlines, the effect none
  return d.Name == "toon" && p.Key == "outline-method" &&
    ((a == "screen" && b == "none") || (a == "none" && b == "screen"));
}
}

TEST(EffectDescriptions, EveryEffectIsDescribedWithAFactory)
{
  ASSERT_GE(vtkfx::EffectDescriptions().size(), 10u);
  for (const Description& d : vtkfx::EffectDescriptions())
  {
    ASSERT_TRUE(d.Make) << d.Name;
    vtkSmartPointer<vtkFXEffect> effect = Make(d, "");
    ASSERT_NE(effect, nullptr) << d.Name;
    // the class's own name for itself is the description's
    EXPECT_EQ(std::string(effect->GetEffectName()), d.Name);
  }
}

// Made with no parameters, an effect is the class as constructed: the
// factory adds no default of its own that the class lacks.
TEST(EffectDescriptions, NoParametersGiveTheClassDefaults)
{
  for (const Description& d : vtkfx::EffectDescriptions())
  {
    vtkSmartPointer<vtkFXEffect> made = Make(d, "");
    vtkSmartPointer<vtkFXEffect> plain = vtkSmartPointer<vtkFXEffect>::Take(made->NewInstance());
    EXPECT_EQ(Printed(made), Printed(plain)) << d.Name;
  }
}

// Each default the description states (where it is a value) is the class's:
// given explicitly it changes nothing.
TEST(EffectDescriptions, StatedDefaultsAreTheClassDefaults)
{
  int checked = 0;
  for (const Description& d : vtkfx::EffectDescriptions())
  {
    const std::string plain = Printed(Make(d, ""));
    for (const ParameterDescription& p : d.Parameters)
    {
      if (!p.HasValueDefault())
      {
        continue; // words: "the actor's colour"
      }
      EXPECT_EQ(Printed(Make(d, p.Key + "=" + p.Default)), plain)
        << d.Name << ":" << p.Key << "=" << p.Default << " is not the class's default";
      ++checked;
    }
  }
  EXPECT_GE(checked, 37); // 37 stated defaults when this test was written
}

// The class keeps every value the description accepts: at each end of the
// range the effect differs from a value just inside it (a class that clamps
// tighter prints the same clamped value for both).
TEST(EffectDescriptions, TheClassKeepsTheWholeDescribedRange)
{
  int checked = 0;
  for (const Description& d : vtkfx::EffectDescriptions())
  {
    for (const ParameterDescription& p : d.Parameters)
    {
      if (p.Type != ParameterType::Number && p.Type != ParameterType::Integer)
      {
        continue;
      }
      // a step the printed six digits tell apart: a thousandth of the useful
      // range at the bottom, of the whole range at the top
      const bool integer = p.Type == ParameterType::Integer;
      const double up = integer ? 1.0 : (p.SliderMax - p.Min) * 1e-3;
      const double down = integer ? 1.0 : (p.Max - p.Min) * 1e-3;
      const std::string more = Companions(d, p);
      auto at = [&](double value) { return Printed(Make(d, p.Key + "=" + Number(value) + more)); };
      EXPECT_NE(at(p.Min), at(p.Min + up)) << d.Name << ":" << p.Key << " at its minimum " << p.Min;
      const std::string atMax = at(p.Max), belowMax = at(p.Max - down);
      EXPECT_NE(atMax, belowMax) << d.Name << ":" << p.Key << " at its maximum " << p.Max;
      ++checked;
    }
  }
  EXPECT_GE(checked, 17); // 17 numbers and integers when this test was written
}

// Every choice reaches the class as a value of its own.
TEST(EffectDescriptions, EveryChoiceIsADifferentEffect)
{
  for (const Description& d : vtkfx::EffectDescriptions())
  {
    for (const ParameterDescription& p : d.Parameters)
    {
      if (p.Type != ParameterType::Choice && p.Type != ParameterType::Flag)
      {
        continue;
      }
      const std::vector<std::string> values =
        p.Type == ParameterType::Flag ? std::vector<std::string>{ "0", "1" } : p.Choices;
      const std::string more = Companions(d, p);
      for (size_t i = 0; i < values.size(); ++i)
      {
        for (size_t j = i + 1; j < values.size(); ++j)
        {
          if (SameEffectByDesign(d, p, values[i], values[j]))
          {
            continue;
          }
          EXPECT_NE(Printed(Make(d, p.Key + "=" + values[i] + more)),
            Printed(Make(d, p.Key + "=" + values[j] + more)))
            << d.Name << ":" << p.Key << "=" << values[i] << " and " << values[j]
            << " make the same effect";
        }
      }
    }
  }
}

// vtkfx-render --help writes each parameter from its type and default, or its Form.
TEST(EffectDescriptions, UsageWritesEachParameterByItsType)
{
  EXPECT_EQ(vtkfx::UsageForm(vtkfx::Number("exponent", "1", "", 0, 10, 1)), "exponent=1");
  EXPECT_EQ(
    vtkfx::UsageForm(vtkfx::Number("shininess", "the actor's", "", 0, 128, 128)), "shininess=X");
  EXPECT_EQ(vtkfx::UsageForm(vtkfx::Integer("bands", "2", "", 2, 64, 8)), "bands=2");
  EXPECT_EQ(vtkfx::UsageForm(vtkfx::Flag("opacity", "0", "")), "opacity=0|1");
  EXPECT_EQ(vtkfx::UsageForm(vtkfx::Choice("mode", "pixel", "", { "pixel", "vertex" })),
    "mode=pixel|vertex");
  EXPECT_EQ(vtkfx::UsageForm(vtkfx::Color("lit", "the actor's colour", "")), "lit=R,G,B");
  EXPECT_EQ(vtkfx::UsageForm(vtkfx::Numbers("up", "0,1,0", "", 3, -1, 1)), "up=0,1,0");
  EXPECT_EQ(vtkfx::UsageForm(vtkfx::Numbers("plane", "none", "", -4, -1, 1)), "plane=X,...");
  EXPECT_EQ(vtkfx::UsageForm(vtkfx::Numbers("plane", "none", "", -4, -1, 1).Writes("NX,NY,NZ,D")),
    "plane=NX,NY,NZ,D");
  // one line a description, broken after a comma before the width
  Description d{ "glow", "",
    { vtkfx::Number("radius", "2", "", 0, 9, 9),
      vtkfx::Choice("mode", "soft", "", { "soft", "hard" }), vtkfx::Color("color", "1,1,1", "") } };
  EXPECT_EQ(vtkfx::UsageList({ d }, "  ", 80), "  glow[:radius=2,mode=soft|hard,color=R,G,B]\n");
  // "  glow[:radius=2,mode=soft|hard," is 32 characters: broken before mode at 31
  EXPECT_EQ(
    vtkfx::UsageList({ d }, "  ", 31), "  glow[:radius=2,\n    mode=soft|hard,color=R,G,B]\n");
  // and "    mode=soft|hard,color=R,G,B]" 31: broken before color at 30
  EXPECT_EQ(vtkfx::UsageList({ d }, "  ", 30),
    "  glow[:radius=2,\n    mode=soft|hard,\n    color=R,G,B]\n");
  Description bare{ "plain", "", {} };
  EXPECT_EQ(
    vtkfx::UsageList({ bare, d }, "", 200), "plain\nglow[:radius=2,mode=soft|hard,color=R,G,B]\n");
}
