// vtkfx-paraview-xml OUTPUT.xml: the plugin's ServerManager XML, written from the
// parameter descriptions vtkfx-render and the viewer read (Module/Effects/vtkfxDescriptions.cxx),
// so that each property's type, range, default and help are written once.
//
// For each effect a ParaView surface can carry: a representation proxy (vtkFXGeometryRepresentation
// named for the effect) and, in each of ParaView's composite representations, a representation
// type "vtkfx NAME" with the effect's properties exposed in one group shown only for that type.
#include "vtkfxDescriptions.h"
#include "vtkfxParaViewNames.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace
{
using vtkfx::Description;
using vtkfx::ParameterDescription;
using vtkfx::ParameterType;

std::string Escape(const std::string& text)
{
  std::string out;
  for (char c : text)
  {
    switch (c)
    {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Number(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

// "1,0,0" -> "1 0 0" (XML default_values)
std::string SpaceSeparated(const std::string& commas)
{
  std::string out = commas;
  for (char& c : out)
  {
    c = c == ',' ? ' ' : c;
  }
  return out;
}

int DefaultComponents(const ParameterDescription& p)
{
  int n = 1;
  for (char c : p.Default)
  {
    n += c == ',';
  }
  return n;
}

// One property of the representation proxy.
void WriteProperty(std::ostream& os, const Description& effect, const ParameterDescription& p)
{
  const std::string name = vtkfx::ParaViewPropertyName(effect.Name, p.Key);
  const std::string label = vtkfx::ParaViewPropertyLabel(p.Key);
  const bool unset = vtkfx::ParaViewUnsetByNegative(p);
  std::string help = p.Help + " (vtkfx-render: --effect " + effect.Name + ":" + p.Key + "=...";
  help += p.Default.empty() ? ")" : "; default " + p.Default + ")";
  if (unset)
  {
    help += ". -1 (the default here): not given, so " + p.Default;
  }
  // the default ParaView shows: the description's, or -1 for "not given"
  const std::string one = unset ? "-1" : p.Default;
  const std::string three = unset ? "-1 -1 -1" : SpaceSeparated(p.Default);
  const std::string common = "name=\"" + name + "\" label=\"" + Escape(label) +
    "\" initial_string=\"" + p.Key + "\" number_of_elements=\"";
  const std::string documentation = "        <Documentation>" + Escape(help) + "</Documentation>\n";
  switch (vtkfx::ParaViewKindOf(p))
  {
    case vtkfx::ParaViewKind::Number:
      os << "      <DoubleVectorProperty command=\"SetNumberParameter\" " << common
         << "1\" default_values=\"" << one << "\">\n"
         << "        <DoubleRangeDomain name=\"range\" min=\"" << Number(p.Min) << "\" max=\""
         << Number(p.SliderMax) << "\"/>\n"
         << documentation << "      </DoubleVectorProperty>\n";
      break;
    case vtkfx::ParaViewKind::Integer:
      os << "      <IntVectorProperty command=\"SetIntegerParameter\" " << common
         << "1\" default_values=\"" << one << "\">\n"
         << "        <IntRangeDomain name=\"range\" min=\"" << Number(p.Min) << "\" max=\""
         << Number(p.SliderMax) << "\"/>\n"
         << documentation << "      </IntVectorProperty>\n";
      break;
    case vtkfx::ParaViewKind::Flag:
      os << "      <IntVectorProperty command=\"SetIntegerParameter\" " << common
         << "1\" default_values=\"" << p.Default << "\">\n"
         << "        <BooleanDomain name=\"bool\"/>\n"
         << documentation << "      </IntVectorProperty>\n";
      break;
    case vtkfx::ParaViewKind::Choice:
    {
      const std::vector<std::string> offered = vtkfx::ParaViewChoices(effect.Name, p);
      os << "      <StringVectorProperty command=\"SetTextParameter\" " << common
         << "1\" default_values=\"" << vtkfx::ParaViewDefaultChoice(effect.Name, p) << "\">\n"
         << "        <StringListDomain name=\"list\">\n";
      for (const std::string& choice : offered)
      {
        os << "          <String value=\"" << choice << "\"/>\n";
      }
      os << "        </StringListDomain>\n" << documentation << "      </StringVectorProperty>\n";
      break;
    }
    case vtkfx::ParaViewKind::Color:
      os << "      <DoubleVectorProperty command=\"SetVectorParameter\" " << common
         << "3\" default_values=\"" << three << "\" panel_widget=\"color_selector\">\n"
         << "        <DoubleRangeDomain name=\"range\" min=\"0 0 0\" max=\"1 1 1\"/>\n"
         << documentation << "      </DoubleVectorProperty>\n";
      break;
    case vtkfx::ParaViewKind::Vector:
    {
      const int n = DefaultComponents(p);
      os << "      <DoubleVectorProperty command=\""
         << (n == 3 ? "SetVectorParameter" : "SetVector4Parameter") << "\" " << common << n
         << "\" default_values=\"" << SpaceSeparated(p.Default) << "\">\n"
         << documentation << "      </DoubleVectorProperty>\n";
      break;
    }
    case vtkfx::ParaViewKind::Text:
      os << "      <StringVectorProperty command=\"SetTextParameter\" " << common
         << "1\" default_values=\"\">\n"
         << documentation << "      </StringVectorProperty>\n";
      break;
    case vtkfx::ParaViewKind::File:
      // a file chooser; the path is read where the representation runs (the server)
      os << "      <StringVectorProperty command=\"SetTextParameter\" " << common
         << "1\" default_values=\"\">\n"
         << "        <FileListDomain name=\"files\"/>\n"
         << documentation << "      </StringVectorProperty>\n";
      break;
  }
}

void WriteRepresentation(std::ostream& os, const Description& effect)
{
  os << "    <RepresentationProxy name=\"" << vtkfx::ParaViewProxyName(effect.Name) << "\"\n"
     << "      class=\"vtkFXGeometryRepresentation\"\n"
     << "      processes=\"client|renderserver|dataserver\"\n"
     << "      base_proxygroup=\"representations\" base_proxyname=\"SurfaceRepresentation\">\n"
     << "      <Documentation>ParaView's Surface drawn with vtkfx's " << Escape(effect.Summary)
     << "</Documentation>\n"
     << "      <StringVectorProperty name=\"vtkfxEffectName\" command=\"SetEffectName\""
     << " number_of_elements=\"1\" default_values=\"" << effect.Name
     << "\" panel_visibility=\"never\"/>\n";
  for (const ParameterDescription& p : effect.Parameters)
  {
    WriteProperty(os, effect, p);
  }
  os << "    </RepresentationProxy>\n";
}

// In one of ParaView's composite representations, the type NAME ("vtkfx Toon") with the
// representation's properties in one group shown only for that type.
void WriteExtension(std::ostream& os, const std::string& composite, const std::string& name,
  const std::vector<std::string>& properties)
{
  const std::string type = vtkfx::ParaViewRepresentationType(name);
  const std::string sub = vtkfx::ParaViewSubProxyName(name);
  os << "    <Extension name=\"" << composite << "\">\n"
     << "      <RepresentationType subproxy=\"" << sub << "\" subtype=\"Surface\" text=\"" << type
     << "\"/>\n"
     << "      <SubProxy>\n"
     << "        <Proxy name=\"" << sub << "\" proxygroup=\"representations\" proxyname=\""
     << vtkfx::ParaViewProxyName(name) << "\"/>\n"
     << "        <ShareProperties subproxy=\"SurfaceRepresentation\">\n"
     << "          <Exception name=\"Input\"/>\n"
     << "          <Exception name=\"Visibility\"/>\n"
     << "          <Exception name=\"Representation\"/>\n"
     << "        </ShareProperties>\n";
  if (!properties.empty())
  {
    os << "        <ExposedProperties>\n"
       << "          <PropertyGroup label=\"" << type << "\">\n";
    for (const std::string& property : properties)
    {
      os << "            <Property name=\"" << property << "\"/>\n";
    }
    os << "            <Hints>\n"
       << "              <PropertyWidgetDecorator type=\"GenericDecorator\" mode=\"visibility\""
       << " property=\"Representation\" value=\"" << type << "\"/>\n"
       << "            </Hints>\n"
       << "          </PropertyGroup>\n"
       << "        </ExposedProperties>\n";
  }
  os << "      </SubProxy>\n"
     << "    </Extension>\n";
}
// Points as sphere impostors (vtkFXSphereImpostorRepresentation): the mapper's radius settings.
// A mapper rather than an effect, so not in the effects' descriptions: written here, once.
const char* const SphereImpostors = "sphere-impostors";

void WriteSphereImpostors(std::ostream& os)
{
  const std::string radius = vtkfx::ParaViewPropertyName(SphereImpostors, "radius");
  const std::string array = vtkfx::ParaViewPropertyName(SphereImpostors, "radius-array");
  const std::string scale = vtkfx::ParaViewPropertyName(SphereImpostors, "radius-scale");
  os << "    <RepresentationProxy name=\"" << vtkfx::ParaViewProxyName(SphereImpostors) << "\"\n"
     << "      class=\"vtkFXSphereImpostorRepresentation\"\n"
     << "      processes=\"client|renderserver|dataserver\"\n"
     << "      base_proxygroup=\"representations\" base_proxyname=\"SurfaceRepresentation\">\n"
     << "      <Documentation>Every point drawn as an exact sphere (vtkfx's sphere impostors, "
        "vtkFXSphereImpostorMapper): the casters of vtkfx Sphere Shadows</Documentation>\n"
     << "      <DoubleVectorProperty name=\"" << radius
     << "\" label=\"Radius\" command=\"SetRadius\""
     << " number_of_elements=\"1\" default_values=\"0.1\">\n"
     << "        <DoubleRangeDomain name=\"range\" min=\"0\" max=\"1\"/>\n"
     << "        <Documentation>every sphere's radius in world units, when Radius Array is not "
        "given or the data lack it</Documentation>\n"
     << "      </DoubleVectorProperty>\n"
     << "      <StringVectorProperty name=\"" << array << "\" label=\"Radius Array\""
     << " command=\"SetRadiusArray\" number_of_elements=\"1\" default_values=\"\">\n"
     << "        <Documentation>a point array of radii (its first component; radius for "
        "ParaView's PDB reader); empty: Radius for every sphere</Documentation>\n"
     << "      </StringVectorProperty>\n"
     << "      <DoubleVectorProperty name=\"" << scale << "\" label=\"Radius Scale\""
     << " command=\"SetRadiusScale\" number_of_elements=\"1\" default_values=\"1\">\n"
     << "        <DoubleRangeDomain name=\"range\" min=\"0\" max=\"4\"/>\n"
     << "        <Documentation>the radius array's values times this</Documentation>\n"
     << "      </DoubleVectorProperty>\n"
     << "    </RepresentationProxy>\n";
  for (const std::string& composite : vtkfx::ParaViewCompositeRepresentations())
  {
    WriteExtension(os, composite, SphereImpostors, { radius, array, scale });
  }
}

// The vtkfx Render View's outline properties, one per parameter of the outline pass
// (vtkFXRenderView::SetOutlineWidth ...); the width's default here is 0, no outlines.
void WriteOutlineProperties(std::ostream& os)
{
  const Description& outline = vtkfx::FindDescription("--pass", "outline");
  for (const ParameterDescription& p : outline.Parameters)
  {
    const std::string name = vtkfx::ParaViewPropertyName(outline.Name, p.Key);
    const bool width = p.Key == "width";
    std::string help =
      p.Help + " (vtkfx-render: --pass outline:" + p.Key + "=...; default " + p.Default + ")";
    if (width)
    {
      help = "outlines drawn after compositing: " + help + ". 0 (the default here): none";
    }
    const std::string common = "name=\"" + name + "\" command=\"Set" + name + "\"";
    const std::string documentation =
      "        <Documentation>" + Escape(help) + "</Documentation>\n";
    switch (vtkfx::ParaViewKindOf(p))
    {
      case vtkfx::ParaViewKind::Number:
        os << "      <DoubleVectorProperty " << common << " number_of_elements=\"1\""
           << " default_values=\"" << (width ? "0" : p.Default) << "\""
           << (width ? "" : " panel_visibility=\"advanced\"") << ">\n"
           << "        <DoubleRangeDomain name=\"range\" min=\"" << Number(p.Min) << "\" max=\""
           << Number(p.SliderMax) << "\"/>\n"
           << documentation << "      </DoubleVectorProperty>\n";
        break;
      case vtkfx::ParaViewKind::Color:
        os << "      <DoubleVectorProperty " << common << " number_of_elements=\"3\""
           << " default_values=\"" << SpaceSeparated(p.Default)
           << "\" panel_widget=\"color_selector\">\n"
           << "        <DoubleRangeDomain name=\"range\" min=\"0 0 0\" max=\"1 1 1\"/>\n"
           << documentation << "      </DoubleVectorProperty>\n";
        break;
      default:
        // a kind of parameter the view has no setter for: the build stops here
        std::cerr << "vtkfx-paraview-xml: the outline pass's parameter " << p.Key
                  << " is neither a number nor a colour; vtkFXRenderView has no setter for it\n";
        std::exit(2);
    }
  }
}

// The vtkfx Render View: ParaView's render view with the oit pass's methods (vtkFXRenderView).
void WriteRenderView(std::ostream& os)
{
  const Description& oit = vtkfx::FindDescription("--pass", "oit");
  const ParameterDescription* method = oit.Find("method");
  os << "  <ProxyGroup name=\"views\">\n"
     << "    <RenderViewProxy name=\"vtkfxRenderView\" class=\"vtkFXRenderView\"\n"
     << "      label=\"vtkfx Render View\" processes=\"client|renderserver|dataserver\"\n"
     << "      base_proxygroup=\"views\" base_proxyname=\"RenderView\">\n"
     << "      <Documentation>ParaView's render view with " << Escape(oit.Summary)
     << "</Documentation>\n"
     << "      <StringVectorProperty name=\"OrderIndependentMethod\""
     << " command=\"SetOrderIndependentMethod\" number_of_elements=\"1\""
     << " default_values=\"paraview\">\n"
     << "        <StringListDomain name=\"list\">\n"
     << "          <String value=\"paraview\"/>\n";
  for (const std::string& choice : method->Choices)
  {
    if (choice != "exact") // the former name of lists
    {
      os << "          <String value=\"" << choice << "\"/>\n";
    }
  }
  os
    << "        </StringListDomain>\n"
    << "        <Documentation>paraview: ParaView's own translucency; otherwise "
    << Escape(method->Help) << " (vtkfx-render: --pass oit:method=...)</Documentation>\n"
    << "      </StringVectorProperty>\n"
    << "      <DoubleVectorProperty name=\"Tolerance\" command=\"SetTolerance\""
    << " number_of_elements=\"1\" default_values=\"0.00392156863\">\n"
    << "        <DoubleRangeDomain name=\"range\" min=\"0\" max=\"1\"/>\n"
    << "        <Documentation>the accuracy budget in colour units (1/255: one 8-bit level): every "
    << "effect's mode=auto takes its cheapest method within it; 0: every exact method "
    << "(vtkfx-render: --tolerance)</Documentation>\n"
    << "      </DoubleVectorProperty>\n";
  WriteOutlineProperties(os);
  os << "    </RenderViewProxy>\n"
     << "  </ProxyGroup>\n";
}
}

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: vtkfx-paraview-xml OUTPUT.xml\n";
    return 2;
  }
  std::ostringstream os;
  os << "<!-- Written by vtkfx-paraview-xml from vtkfx's parameter descriptions: do not edit -->\n"
     << "<ServerManagerConfiguration>\n"
     << "  <ProxyGroup name=\"representations\">\n";
  for (const Description& effect : vtkfx::EffectDescriptions())
  {
    if (vtkfx::ParaViewCarries(effect.Name))
    {
      WriteRepresentation(os, effect);
      for (const std::string& composite : vtkfx::ParaViewCompositeRepresentations())
      {
        std::vector<std::string> properties;
        for (const ParameterDescription& p : effect.Parameters)
        {
          properties.push_back(vtkfx::ParaViewPropertyName(effect.Name, p.Key));
        }
        WriteExtension(os, composite, effect.Name, properties);
      }
    }
  }
  WriteSphereImpostors(os);
  os << "  </ProxyGroup>\n";
  WriteRenderView(os);
  os << "</ServerManagerConfiguration>\n";
  // written whole or not at all: a failed run leaves the earlier file
  const std::string out = argv[1];
  {
    std::ofstream file(out + ".tmp");
    file << os.str();
    if (!file.good())
    {
      std::cerr << "vtkfx-paraview-xml: cannot write " << out << ".tmp\n";
      return 2;
    }
  }
  if (std::rename((out + ".tmp").c_str(), out.c_str()) != 0)
  {
    std::cerr << "vtkfx-paraview-xml: cannot write " << out << "\n";
    return 2;
  }
  return 0;
}
