/**
 * @class   vtkFXFrameReport
 * @brief   A renderer's accuracy budget, and what its last frame chose to
 *          meet it: for each actor's effect and each pass, the method
 *          drawn, why, and the bound on its error.
 *
 * The budget is one tolerance in colour units (default 1/255: one level of an
 * 8-bit image): every effect and pass with a cheaper method than its exact
 * one takes it only where a bound on what it changes in a pixel's colour is
 * within the tolerance, decided before each draw from what the frame
 * measures (vtkFXEffect::ChooseVariant). Each decision is recorded here:
 *
 * @code
 * vtkFXFrameReport* report = vtkFXFrameReport::For(renderer);
 * report->SetTolerance(0.5 / 255);
 * window->Render();
 * for (int i = 0; i < report->GetNumberOfEntries(); ++i)
 *   std::cout << report->GetSubject(i) << " " << report->GetWhat(i) << ": "
 *             << report->GetMode(i) << " (" << report->GetReason(i) << ")\n";
 * @endcode
 *
 * The report lives in the renderer's information (vtkRenderer::
 * GetInformation), made by For on first use; the entries are those of the
 * frame the renderer drew last (cleared as each frame starts, on the
 * renderer's StartEvent). A subject drawn several times in a frame (a pass
 * drawing the translucent geometry twice) has one entry, its last choice. A
 * tolerance of 0 takes every exact method. An effect stack may set a
 * tolerance of its own (vtkFXEffectStack::SetTolerance) that replaces the
 * renderer's for its actor.
 *
 * The bounds assume colours in [0, 1]: an opacity bound is a colour bound,
 * since a blended colour changes by at most the change in opacity times the
 * difference of two colours in [0, 1].
 *
 * @sa vtkFXEffect::ChooseVariant vtkFXEffectStack::SetTolerance
 */
#ifndef vtkFXFrameReport_h
#define vtkFXFrameReport_h

#include "vtkObject.h"
#include "vtkWeakPointer.h"     // the renderer and the subjects
#include "vtkfxEffectsModule.h" // for the export macro

#include <string> // the entries' texts
#include <vector> // the entries

class vtkInformationObjectBaseKey;
class vtkRenderer;

class VTKFXEFFECTS_EXPORT vtkFXFrameReport : public vtkObject
{
public:
  static vtkFXFrameReport* New();
  vtkTypeMacro(vtkFXFrameReport, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The report of `renderer`: For makes and attaches one if there is none;
   * Find returns nullptr then. ToleranceFor is the renderer's tolerance, or
   * the default (1/255) for a renderer without a report (or none).
   */
  static vtkFXFrameReport* For(vtkRenderer* renderer);
  static vtkFXFrameReport* Find(vtkRenderer* renderer);
  static double ToleranceFor(vtkRenderer* renderer);
  static double GetDefaultTolerance() { return 1.0 / 255.0; }
  ///@}

  ///@{
  /**
   * The accuracy budget in colour units, in [0, 1]: the largest change in a
   * pixel's colour a cheaper method may make. Default: 1/255. A change takes
   * effect at the next draw. Out of range or not a number: an error naming
   * the parameter, and the previous value is kept.
   */
  void SetTolerance(double tolerance);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /**
   * The last frame's entries, in the order they were first made: the
   * subject (an actor, "CLASS (ADDRESS)", or a pass by its class), what
   * chose (an effect's name, or a pass's), the method drawn, why, the bound
   * on its colour error against the exact method (0 for the exact method
   * itself; infinite where none is known) and whether that bound is within
   * the tolerance the choice was made with. Out of range: nullptr, or 0.
   */
  int GetNumberOfEntries() const { return static_cast<int>(this->Entries.size()); }
  const char* GetSubject(int i) const;
  vtkObject* GetSubjectObject(int i) const;
  const char* GetWhat(int i) const;
  const char* GetMode(int i) const;
  const char* GetReason(int i) const;
  double GetErrorBound(int i) const;
  double GetToleranceUsed(int i) const;
  bool GetWithinTolerance(int i) const;
  /// The index of the entry of `subject` made by `what`, or -1.
  int FindEntry(vtkObject* subject, const char* what) const;
  ///@}

  /// How many frames the renderer started since the report was made.
  vtkGetMacro(Frame, unsigned long);

  /**
   * The entries as JSON: {"tolerance": T, "frame": F, "entries": [{"subject",
   * "what", "mode", "reason", "bound", "tolerance", "within"}, ...]}, an
   * infinite bound written as null (JSON has no infinity).
   */
  std::string ToJSON() const;

  /**
   * For effects' stacks and passes: records the choice `what` made for
   * `subject` in this frame (replacing its earlier entry of the frame).
   */
  void Record(vtkObject* subject, const std::string& what, const std::string& mode,
    const std::string& reason, double bound, double tolerance);

  /// Begins a frame: no entries. Called on the renderer's StartEvent.
  void StartFrame();

  /// The key of the renderer's information that holds the report.
  static vtkInformationObjectBaseKey* ReportKey();

protected:
  vtkFXFrameReport();
  ~vtkFXFrameReport() override;

private:
  vtkFXFrameReport(const vtkFXFrameReport&) = delete;
  void operator=(const vtkFXFrameReport&) = delete;

  struct Entry
  {
    vtkWeakPointer<vtkObject> SubjectObject;
    std::string Subject, What, Mode, Reason;
    double Bound = 0.0, Tolerance = 0.0;
  };
  const Entry* At(int i) const;
  std::vector<Entry> Entries;
  double Tolerance = 1.0 / 255.0;
  unsigned long Frame = 0;
  vtkWeakPointer<vtkRenderer> Renderer; // whose StartEvent clears the entries
  unsigned long StartObserver = 0;
};

#endif
