// vtkfx._command: vtkfx-render's command layer for Python. The Pythonic
// functions (vtkfx.add_effect, vtkfx.set_pass) hand their keyword arguments
// here as vtkfx-render's NAME:k=v strings, so they are checked against the
// same descriptions with the same messages, and the effects are made by the
// same factories (each effect's description, beside its class; vtkfxDescriptions.h).
#include "vtkfxDescriptions.h"
#include "vtkfxRenderScene.h"

#include <vtkActor.h>
#include <vtkFXEffect.h>
#include <vtkFXEffectStack.h>
#include <vtkPythonUtil.h>
#include <vtkRenderPass.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>

#include <Python.h>

#include <string>
#include <vector>

namespace
{
// (object, "NAME:k=v,...") from Python, and the VTK object of `type`.
template <typename T>
bool Arguments(PyObject* args, const char* type, T** object, std::string& text)
{
  PyObject* py = nullptr;
  const char* spec = nullptr;
  if (!PyArg_ParseTuple(args, "Os", &py, &spec))
  {
    return false;
  }
  *object = T::SafeDownCast(vtkPythonUtil::GetPointerFromObject(py, type));
  if (!*object)
  {
    PyErr_Format(PyExc_TypeError, "expected a %s", type);
    return false;
  }
  text = spec;
  return true;
}

PyObject* AddEffect(PyObject*, PyObject* args)
{
  vtkActor* actor = nullptr;
  std::string text;
  if (!Arguments(args, "vtkActor", &actor, text))
  {
    return nullptr;
  }
  try
  {
    const vtkfx::NamedParameters given = vtkfx::NamedParameters::Parse(text, "--effect");
    const vtkfx::Description& description = vtkfx::FindDescription("--effect", given.Name);
    vtkfx::CheckParameters(description, given, "--effect");
    vtkSmartPointer<vtkFXEffect> effect = description.Make(given, actor->GetProperty());
    vtkfx::PrepareActorForEffect(given, effect, actor);
    vtkFXEffectStack::For(actor)->AddEffect(effect);
    return vtkPythonUtil::GetObjectFromPointer(effect);
  }
  catch (const vtkfx::UsageError& error)
  {
    PyErr_SetString(PyExc_ValueError, error.what());
    return nullptr;
  }
}

PyObject* SetPasses(PyObject*, PyObject* args)
{
  PyObject* py = nullptr;
  PyObject* list = nullptr;
  if (!PyArg_ParseTuple(args, "OO!", &py, &PyList_Type, &list))
  {
    return nullptr;
  }
  auto* renderer =
    vtkRenderer::SafeDownCast(vtkPythonUtil::GetPointerFromObject(py, "vtkRenderer"));
  if (!renderer)
  {
    PyErr_SetString(PyExc_TypeError, "expected a vtkRenderer");
    return nullptr;
  }
  try
  {
    std::vector<vtkfx::NamedParameters> passes;
    for (Py_ssize_t i = 0; i < PyList_Size(list); ++i)
    {
      const char* spec = PyUnicode_AsUTF8(PyList_GetItem(list, i));
      if (!spec)
      {
        return nullptr;
      }
      vtkfx::NamedParameters given = vtkfx::NamedParameters::Parse(spec, "--pass");
      vtkfx::CheckParameters(vtkfx::FindDescription("--pass", given.Name), given, "--pass");
      passes.push_back(given);
    }
    // The chain vtkfx-render builds, on the caller's renderer.
    vtkfx::Scene scene;
    scene.Renderer = renderer;
    scene.Steps = vtkSmartPointer<vtkRenderStepsPass>::New();
    scene.TranslucentGeometry = scene.Steps->GetTranslucentPass();
    vtkfx::InstallPasses(scene, passes, {});
    return vtkPythonUtil::GetObjectFromPointer(renderer->GetPass());
  }
  catch (const vtkfx::UsageError& error)
  {
    PyErr_SetString(PyExc_ValueError, error.what());
    return nullptr;
  }
}

PyObject* ListEffects(PyObject*, PyObject*)
{
  return PyUnicode_FromString(vtkfx::ListDescriptions().c_str());
}

// The names of the effects (or passes) in the descriptions' order: a list of str.
PyObject* Names(const std::vector<vtkfx::Description>& descriptions)
{
  PyObject* names = PyList_New(0);
  for (const vtkfx::Description& d : descriptions)
  {
    PyObject* name = PyUnicode_FromString(d.Name.c_str());
    PyList_Append(names, name);
    Py_DECREF(name);
  }
  return names;
}

PyObject* EffectNames(PyObject*, PyObject*)
{
  return Names(vtkfx::EffectDescriptions());
}

PyObject* PassNames(PyObject*, PyObject*)
{
  return Names(vtkfx::PassDescriptions());
}

PyMethodDef Methods[] = {
  { "add_effect", AddEffect, METH_VARARGS,
    "add_effect(actor, 'NAME:k=v,...'): checks as vtkfx-render does, makes the effect, adds it "
    "to the actor's stack and returns it" },
  { "set_passes", SetPasses, METH_VARARGS,
    "set_passes(renderer, ['NAME:k=v,...', ...]): installs vtkfx-render's pass chain on the "
    "renderer and returns the renderer's pass" },
  { "list_effects", ListEffects, METH_NOARGS, "the text of vtkfx-render --list-effects" },
  { "effect_names", EffectNames, METH_NOARGS, "the effects' names, as vtkfx-render takes them" },
  { "pass_names", PassNames, METH_NOARGS, "the passes' names, as vtkfx-render takes them" },
  { nullptr, nullptr, 0, nullptr },
};

PyModuleDef Module = { PyModuleDef_HEAD_INIT, "_command",
  "vtkfx-render's command layer: parameter checking and factories", -1, Methods, nullptr, nullptr,
  nullptr, nullptr };
}

PyMODINIT_FUNC PyInit__command() // NOLINT(bugprone-reserved-identifier): Python's name for it
{
  return PyModule_Create(&Module);
}
