#include "vtkFXFrameReport.h"

#include "vtkCallbackCommand.h"          // the renderer's StartEvent
#include "vtkCommand.h"                  // StartEvent
#include "vtkInformation.h"              // the renderer's keys
#include "vtkInformationObjectBaseKey.h" // the report's key
#include "vtkObjectFactory.h"            // for vtkStandardNewMacro
#include "vtkRenderer.h"                 // GetInformation

#include <cmath>   // std::isfinite
#include <cstdio>  // std::snprintf
#include <iomanip> // the JSON's numbers
#include <sstream> // the JSON

vtkStandardNewMacro(vtkFXFrameReport);

vtkInformationKeyMacro(vtkFXFrameReport, ReportKey, ObjectBase);

namespace
{
void OnStart(vtkObject*, unsigned long, void* report, void*)
{
  static_cast<vtkFXFrameReport*>(report)->StartFrame();
}

std::string Quoted(const std::string& text)
{
  std::string out = "\"";
  for (char c : text)
  {
    if (c == '"' || c == '\\')
    {
      out += '\\';
      out += c;
    }
    else if (static_cast<unsigned char>(c) < 0x20)
    {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", static_cast<unsigned>(c));
      out += escaped;
    }
    else
    {
      out += c;
    }
  }
  return out + "\"";
}

std::string Number(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  std::ostringstream out;
  out << std::setprecision(9) << value;
  return out.str();
}
}

//------------------------------------------------------------------------------
vtkFXFrameReport::vtkFXFrameReport() = default;

vtkFXFrameReport::~vtkFXFrameReport()
{
  if (this->Renderer && this->StartObserver)
  {
    this->Renderer->RemoveObserver(this->StartObserver);
  }
}

//------------------------------------------------------------------------------
vtkFXFrameReport* vtkFXFrameReport::Find(vtkRenderer* renderer)
{
  vtkInformation* keys = renderer ? renderer->GetInformation() : nullptr;
  return keys ? vtkFXFrameReport::SafeDownCast(keys->Get(ReportKey())) : nullptr;
}

//------------------------------------------------------------------------------
vtkFXFrameReport* vtkFXFrameReport::For(vtkRenderer* renderer)
{
  if (!renderer)
  {
    return nullptr;
  }
  if (vtkFXFrameReport* found = Find(renderer))
  {
    return found;
  }
  if (!renderer->GetInformation())
  {
    vtkNew<vtkInformation> keys;
    renderer->SetInformation(keys);
  }
  vtkNew<vtkFXFrameReport> report;
  report->Renderer = renderer;
  vtkNew<vtkCallbackCommand> start;
  start->SetCallback(OnStart);
  start->SetClientData(report.Get());
  report->StartObserver = renderer->AddObserver(vtkCommand::StartEvent, start);
  renderer->GetInformation()->Set(ReportKey(), report);
  return report;
}

//------------------------------------------------------------------------------
double vtkFXFrameReport::ToleranceFor(vtkRenderer* renderer)
{
  vtkFXFrameReport* report = Find(renderer);
  return report ? report->Tolerance : GetDefaultTolerance();
}

//------------------------------------------------------------------------------
void vtkFXFrameReport::SetTolerance(double tolerance)
{
  if (!(tolerance >= 0.0 && tolerance <= 1.0))
  {
    vtkErrorMacro(<< "tolerance: " << tolerance
                  << " is not a colour difference in [0, 1]; it stays " << this->Tolerance);
    return;
  }
  if (tolerance != this->Tolerance)
  {
    this->Tolerance = tolerance;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFXFrameReport::StartFrame()
{
  this->Entries.clear();
  ++this->Frame;
}

//------------------------------------------------------------------------------
void vtkFXFrameReport::Record(vtkObject* subject, const std::string& what, const std::string& mode,
  const std::string& reason, double bound, double tolerance)
{
  Entry* entry = nullptr;
  for (Entry& e : this->Entries)
  {
    if (e.SubjectObject.Get() == subject && e.What == what)
    {
      entry = &e;
      break;
    }
  }
  if (!entry)
  {
    this->Entries.emplace_back();
    entry = &this->Entries.back();
    entry->SubjectObject = subject;
    std::ostringstream name;
    name << (subject ? subject->GetClassName() : "(none)") << " (" << subject << ")";
    entry->Subject = name.str();
    entry->What = what;
  }
  entry->Mode = mode;
  entry->Reason = reason;
  entry->Bound = bound;
  entry->Tolerance = tolerance;
}

//------------------------------------------------------------------------------
const vtkFXFrameReport::Entry* vtkFXFrameReport::At(int i) const
{
  return i >= 0 && i < this->GetNumberOfEntries() ? &this->Entries[static_cast<size_t>(i)]
                                                  : nullptr;
}

const char* vtkFXFrameReport::GetSubject(int i) const
{
  const Entry* e = this->At(i);
  return e ? e->Subject.c_str() : nullptr;
}

vtkObject* vtkFXFrameReport::GetSubjectObject(int i) const
{
  const Entry* e = this->At(i);
  return e ? e->SubjectObject.Get() : nullptr;
}

const char* vtkFXFrameReport::GetWhat(int i) const
{
  const Entry* e = this->At(i);
  return e ? e->What.c_str() : nullptr;
}

const char* vtkFXFrameReport::GetMode(int i) const
{
  const Entry* e = this->At(i);
  return e ? e->Mode.c_str() : nullptr;
}

const char* vtkFXFrameReport::GetReason(int i) const
{
  const Entry* e = this->At(i);
  return e ? e->Reason.c_str() : nullptr;
}

double vtkFXFrameReport::GetErrorBound(int i) const
{
  const Entry* e = this->At(i);
  return e ? e->Bound : 0.0;
}

double vtkFXFrameReport::GetToleranceUsed(int i) const
{
  const Entry* e = this->At(i);
  return e ? e->Tolerance : 0.0;
}

bool vtkFXFrameReport::GetWithinTolerance(int i) const
{
  const Entry* e = this->At(i);
  return e && e->Bound <= e->Tolerance;
}

int vtkFXFrameReport::FindEntry(vtkObject* subject, const char* what) const
{
  for (int i = 0; what && i < this->GetNumberOfEntries(); ++i)
  {
    if (this->Entries[static_cast<size_t>(i)].SubjectObject.Get() == subject &&
      this->Entries[static_cast<size_t>(i)].What == what)
    {
      return i;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
std::string vtkFXFrameReport::ToJSON() const
{
  std::ostringstream out;
  out << "{\"tolerance\": " << Number(this->Tolerance) << ", \"frame\": " << this->Frame
      << ", \"entries\": [";
  for (size_t i = 0; i < this->Entries.size(); ++i)
  {
    const Entry& e = this->Entries[i];
    out << (i ? ",\n  " : "\n  ") << "{\"subject\": " << Quoted(e.Subject)
        << ", \"what\": " << Quoted(e.What) << ", \"mode\": " << Quoted(e.Mode)
        << ", \"reason\": " << Quoted(e.Reason) << ", \"bound\": " << Number(e.Bound)
        << ", \"tolerance\": " << Number(e.Tolerance)
        << ", \"within\": " << (e.Bound <= e.Tolerance ? "true" : "false") << "}";
  }
  out << (this->Entries.empty() ? "]}\n" : "\n]}\n");
  return out.str();
}

//------------------------------------------------------------------------------
void vtkFXFrameReport::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "Frame: " << this->Frame << "\n";
  os << indent << "Entries: " << this->Entries.size() << "\n";
  for (const Entry& e : this->Entries)
  {
    os << indent.GetNextIndent() << e.Subject << " " << e.What << ": " << e.Mode << " (" << e.Reason
       << "), bound " << e.Bound << "\n";
  }
}
