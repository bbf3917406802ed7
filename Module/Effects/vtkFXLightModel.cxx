#include "vtkFXLightModel.h"

#include "vtkFXLightFunctions.h" // GLSL: vtkfxLightVector, vtkfxAddHeadlight, vtkfxAddLight

#include "vtkLight.h"           // KeyLight
#include "vtkLightCollection.h" // KeyLight
#include "vtkRenderer.h"        // KeyLight

#include <sstream> // generated code

namespace
{
void AddFunctions(vtkFXShaderCode& code)
{
  code.AddFunction("vtkfxLight", vtkFXLightFunctions);
}

// Light i's colour at the point of view-space position P: VTK's, times the
// part of the light each effect says reaches the point (Context::LightFactors).
std::string Color(const vtkFXShaderCode::Context& context, int i, const std::string& P)
{
  std::string color = "lightColor" + std::to_string(i);
  if (context.LightFactors.empty())
  {
    return color;
  }
  std::string product = "(";
  for (const std::string& f : context.LightFactors)
  {
    product += f + "(" + std::to_string(i) + ", " + P + ") * ";
  }
  return product + color + ")";
}
}

//------------------------------------------------------------------------------
bool vtkFXLightModel::IsLit(const vtkFXShaderCode::Context& context)
{
  return context.LightComplexity > 0 && context.NumberOfLights > 0;
}

//------------------------------------------------------------------------------
std::string vtkFXLightModel::LightVector(const vtkFXShaderCode::Context& context,
  vtkFXShaderCode& code, int i, const std::string& normal, const std::string& position,
  const std::string& L, const std::string& a)
{
  const std::string n = std::to_string(i);
  std::ostringstream out;
  if (context.LightComplexity == 1)
  {
    // VTK's headlight shines along the view axis
    out << "    vec3 " << L << " = vec3(0.0, 0.0, 1.0);\n    float " << a << " = 1.0;\n";
  }
  else if (context.LightComplexity == 2)
  {
    out << "    vec3 " << L << " = -lightDirectionVC" << n << ";\n    float " << a << " = 1.0;\n";
  }
  else
  {
    AddFunctions(code);
    out << "    vec3 " << L << ";\n    float " << a << " = vtkfxLightVector(" << normal << ", "
        << position << ", lightDirectionVC" << n << ", lightPositionVC" << n << ", lightAttenuation"
        << n << ", lightConeAngle" << n << ", lightExponent" << n << ", lightPositional" << n
        << " != 0, " << L << ");\n";
  }
  return out.str();
}

//------------------------------------------------------------------------------
std::string vtkFXLightModel::AddLightTerms(const vtkFXShaderCode::Context& context,
  vtkFXShaderCode& code, const std::string& N, const std::string& V, const std::string& P,
  const std::string& shininess, const std::string& diffuse, const std::string& specular,
  const std::string& specularWeight)
{
  AddFunctions(code);
  const bool weighted = !specularWeight.empty();
  // a weighted light's highlight goes to its own sum first
  const std::string s = weighted ? "vtkfxS" : specular;
  std::ostringstream out;
  for (int i = 0; i < context.NumberOfLights; ++i)
  {
    if (context.LightComplexity == 1 && !weighted)
    {
      out << "    vtkfxAddHeadlight(" << N << ", " << Color(context, i, P) << ", " << shininess
          << ", " << diffuse << ", " << specular << ");\n";
      continue;
    }
    out << "    {\n";
    if (context.LightComplexity == 1)
    {
      out << "    vec3 L = vec3(0.0, 0.0, 1.0); // VTK's headlight\n";
    }
    else
    {
      out << LightVector(context, code, i, N, P, "L", "a");
    }
    if (weighted)
    {
      // L + V is zero only for a light straight behind the surface seen,
      // which adds no highlight
      out << "    vec3 H = L + " << V << ";\n    H = dot(H, H) > 0.0 ? normalize(H) : " << N
          << ";\n    vec3 vtkfxS = vec3(0.0);\n";
    }
    if (context.LightComplexity == 1)
    {
      out << "    vtkfxAddHeadlight(" << N << ", " << Color(context, i, P) << ", " << shininess
          << ", " << diffuse << ", " << s << ");\n";
    }
    else
    {
      out << "    vtkfxAddLight(" << N << ", " << V << ", L, a, " << Color(context, i, P) << ", "
          << shininess << ", " << diffuse << ", " << s << ");\n";
    }
    if (weighted)
    {
      out << "    " << specular << " += (" << specularWeight << ") * vtkfxS;\n";
    }
    out << "    }\n";
  }
  return out.str();
}

//------------------------------------------------------------------------------
std::string vtkFXLightModel::ForEachLight(const vtkFXShaderCode::Context& context,
  vtkFXShaderCode& code, const std::string& N, const std::string& P, const std::string& statements)
{
  std::ostringstream out;
  for (int i = 0; i < context.NumberOfLights; ++i)
  {
    out << "    {\n"
        << (context.LightComplexity == 1
               ? std::string("    vec3 L = vec3(0.0, 0.0, 1.0); // VTK's headlight\n"
                             "    float a = 1.0;\n")
               : LightVector(context, code, i, N, P, "L", "a"))
        << "    vec3 C = " << Color(context, i, P) << ";\n"
        << statements << "    }\n";
  }
  return out.str();
}

//------------------------------------------------------------------------------
std::string vtkFXLightModel::VertexUniforms(const vtkFXShaderCode::Context& context)
{
  std::ostringstream out;
  for (int i = 0; i < context.NumberOfLights; ++i)
  {
    const std::string n = std::to_string(i);
    out << "uniform vec3 lightColor" << n << ";\n";
    if (context.LightComplexity >= 2)
    {
      out << "uniform vec3 lightDirectionVC" << n << ";\n";
    }
    if (context.LightComplexity >= 3)
    {
      out << "uniform vec3 lightPositionVC" << n << ";\nuniform vec3 lightAttenuation" << n
          << ";\nuniform float lightConeAngle" << n << ";\nuniform float lightExponent" << n
          << ";\nuniform int lightPositional" << n << ";\n";
    }
  }
  return out.str();
}

//------------------------------------------------------------------------------
int vtkFXLightModel::KeyLight(vtkRenderer* renderer)
{
  vtkLightCollection* lights = renderer ? renderer->GetLights() : nullptr;
  if (!lights)
  {
    return 0;
  }
  int key = 0, index = 0;
  double brightest = -1.0;
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (light->GetSwitch() <= 0) // VTK numbers the switched-on lights only
    {
      continue;
    }
    const double* c = light->GetDiffuseColor();
    const double brightness = light->GetIntensity() * (c[0] + c[1] + c[2]) / 3.0;
    if (brightness > brightest)
    {
      brightest = brightness;
      key = index;
    }
    ++index;
  }
  return key;
}

//------------------------------------------------------------------------------
int vtkFXLightModel::UniformIndex(vtkRenderer* renderer, vtkLight* light)
{
  vtkLightCollection* lights = renderer && light ? renderer->GetLights() : nullptr;
  if (!lights)
  {
    return -1;
  }
  int index = 0;
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* l = lights->GetNextLight(it))
  {
    if (l->GetSwitch() <= 0)
    {
      continue;
    }
    if (l == light)
    {
      return index;
    }
    ++index;
  }
  return -1;
}

//------------------------------------------------------------------------------
vtkLight* vtkFXLightModel::LightOfUniform(vtkRenderer* renderer, int index)
{
  vtkLightCollection* lights = renderer && index >= 0 ? renderer->GetLights() : nullptr;
  if (!lights)
  {
    return nullptr;
  }
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* l = lights->GetNextLight(it))
  {
    if (l->GetSwitch() > 0 && index-- == 0)
    {
      return l;
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
std::string vtkFXLightModel::RedrawPhong(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  code.RequireNormal = true;
  code.RequireView = true;
  code.RequireSeenNormal = true;
  return "#ifndef vtkfxPhongRedrawn\n#define vtkfxPhongRedrawn\n"
         "  { // VTK's lighting again, each light times what reaches the point of it\n"
         "    vec3 d = vec3(0.0), s = vec3(0.0);\n" +
    AddLightTerms(
      context, code, "vtkfxNSeen", "vtkfxV", context.PositionVC, "specularPower", "d", "s") +
    "    gl_FragData[0] = vec4(ambientColor + d * diffuseColor + s * specularColor, opacity);\n"
    "  }\n#endif\n";
}
