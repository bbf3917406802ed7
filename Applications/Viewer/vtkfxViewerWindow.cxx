#include "vtkfxViewerWindow.h"

#include "vtkfxDescriptions.h" // the panels' contents

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkFXEffect.h>
#include <vtkFXEffectStack.h>
#include <vtkFXFrameReport.h> // the accuracy budget and what the frame chose
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QToolBox>
#include <QVBoxLayout>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional> // the text fields
#include <iostream>
#include <sstream>

namespace vtkfx
{
namespace
{
constexpr int SliderSteps = 1000;

std::string Format(double value)
{
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

void SetGiven(NamedParameters& given, const std::string& key, const std::string& value)
{
  for (auto& parameter : given.Parameters)
  {
    if (parameter.first == key)
    {
      parameter.second = value;
      return;
    }
  }
  given.Parameters.emplace_back(key, value);
}

// Back to the default: the parameter is no longer given.
void Unset(NamedParameters& given, const std::string& key)
{
  auto& list = given.Parameters;
  list.erase(std::remove_if(list.begin(), list.end(),
               [&key](const std::pair<std::string, std::string>& kv) { return kv.first == key; }),
    list.end());
}

// A colour button shows its colour as its background.
void Paint(QPushButton* button, const std::array<double, 3>& rgb, bool isDefault)
{
  const QColor c = QColor::fromRgbF(rgb[0], rgb[1], rgb[2]);
  button->setText(isDefault ? "default" : c.name());
  const QString style = QString("background-color: %1; color: %2");
  button->setStyleSheet(style.arg(c.name(), c.lightnessF() > 0.5 ? "black" : "white"));
}

// A panel's width: the controls are laid out for it.
const int PanelWidth = 336;

// A panel page in its own scroll area, named as the page (SelectPanel finds it).
QWidget* Scrolled(QWidget* page)
{
  auto* scroll = new QScrollArea;
  scroll->setObjectName(page->objectName());
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(page);
  return scroll;
}

double Seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}

//------------------------------------------------------------------------------
ViewerWindow::ViewerWindow(const RenderOptions& options)
  : Options(options)
{
  this->Built = BuildScene(options, std::cerr);
  if (options.Tolerance >= 0.0) // --tolerance
  {
    vtkFXFrameReport::For(this->Built.Renderer)->SetTolerance(options.Tolerance);
  }
  this->EffectStates.resize(this->Built.Actors.size());
  this->EffectOrder.resize(this->Built.Actors.size());
  for (size_t a = 0; a < options.Actors.size(); ++a)
  {
    for (const NamedParameters& effect : options.Actors[a].Effects)
    {
      PanelState& state = this->EffectStates[a][effect.Name];
      state.Enabled = true;
      state.Given = effect;
      this->EffectOrder[a].push_back(effect.Name);
    }
  }
  for (const NamedParameters& pass : options.Passes)
  {
    PanelState& state = this->PassStates[pass.Name];
    state.Enabled = true;
    state.Given = pass;
  }

  // The view: VTK's generic window inside the widget; no multisampling, as
  // vtkfx-render's windows (peeling needs it off on llvmpipe).
  this->View = new QVTKOpenGLNativeWidget;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  window->SetMultiSamples(0);
  window->AddRenderer(this->Built.Renderer);
  this->View->setRenderWindow(window);
  this->View->setFixedSize(options.Width, options.Height);

  // The frame-time readout: the render window's StartEvent to its EndEvent.
  vtkNew<vtkCallbackCommand> start, end;
  start->SetClientData(this);
  start->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
    static_cast<ViewerWindow*>(data)->FrameStart = Seconds();
  });
  end->SetClientData(this);
  end->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
    auto* self = static_cast<ViewerWindow*>(data);
    self->LastFrameMs = 1000 * (Seconds() - self->FrameStart);
    ++self->FramesDrawn;
    if (!self->FrameTimeFrozen)
    {
      self->FrameTime->setText(QString("frame %1 ms").arg(self->LastFrameMs, 0, 'f', 1));
    }
    self->ShowChoices();
  });
  this->FrameObservers[0] = window->AddObserver(vtkCommand::StartEvent, start);
  this->FrameObservers[1] = window->AddObserver(vtkCommand::EndEvent, end);

  // Tall enough for the longest panel (cutaway's eleven parameters) to show
  // whole; each page scrolls on its own if the window is made smaller.
  this->Panels = new QToolBox;
  this->Panels->setFixedWidth(PanelWidth + 24); // the panel, the tool box's frame, a scroll bar
  this->Panels->setMinimumHeight(640);
  this->BuildPanels();

  auto* central = new QWidget;
  auto* layout = new QHBoxLayout(central);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(this->View, 0, Qt::AlignTop);
  layout->addWidget(this->Panels);
  this->setCentralWidget(central);
  this->FrameTime = new QLabel("frame -- ms");
  this->Problem = new QLabel;
  this->statusBar()->addWidget(this->FrameTime);
  this->statusBar()->addWidget(this->Problem, 1);
  this->setWindowTitle("vtkfx-viewer");
}

//------------------------------------------------------------------------------
ViewerWindow::~ViewerWindow()
{
  vtkRenderWindow* window = this->GetRenderWindow();
  if (window && this->FrameObservers[0])
  {
    window->RemoveObserver(this->FrameObservers[0]);
    window->RemoveObserver(this->FrameObservers[1]);
  }
}

//------------------------------------------------------------------------------
vtkRenderWindow* ViewerWindow::GetRenderWindow() const
{
  return this->View ? this->View->renderWindow() : nullptr;
}

//------------------------------------------------------------------------------
bool ViewerWindow::SelectPanel(const std::string& name)
{
  for (int i = 0; i < this->Panels->count(); ++i)
  {
    if (this->Panels->widget(i)->objectName().toStdString() == name)
    {
      this->Panels->setCurrentIndex(i);
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
QPixmap ViewerWindow::GrabOpenPanel() const
{
  auto* scroll = qobject_cast<QScrollArea*>(this->Panels->currentWidget());
  QWidget* panel = scroll ? scroll->widget() : this->Panels->currentWidget();
  if (!panel)
  {
    return QPixmap();
  }
  // laid out at a fixed width and its contents' height, whatever space the tool box leaves it
  panel->resize(PanelWidth,
    panel->heightForWidth(PanelWidth) > 0 ? panel->heightForWidth(PanelWidth)
                                          : panel->sizeHint().height());
  return panel->grab();
}

//------------------------------------------------------------------------------
void ViewerWindow::FreezeFrameTimeReadout(const std::string& text)
{
  this->FrameTimeFrozen = true;
  this->FrameTime->setText(QString::fromStdString(text));
}

//------------------------------------------------------------------------------
void ViewerWindow::BuildPanels()
{
  // The first item chooses the actor the effect panels edit.
  auto* actors = new QWidget;
  actors->setObjectName("scene");
  auto* form = new QFormLayout(actors);
  auto* choice = new QComboBox;
  choice->setObjectName("scene.actor");
  for (size_t a = 0; a < this->Options.Actors.size(); ++a)
  {
    const ActorOptions& actor = this->Options.Actors[a];
    choice->addItem(QString("%1: %2").arg(a + 1).arg(QString::fromStdString(
      actor.Input.empty() ? actor.Source.Name : actor.Input.substr(actor.Input.rfind('/') + 1))));
  }
  choice->setCurrentIndex(this->Actor);
  QObject::connect(choice, QOverload<int>::of(&QComboBox::currentIndexChanged), [this](int index) {
    this->Actor = index;
    // the effect panels now show that actor's effects
    const int open = this->Panels->currentIndex();
    while (this->Panels->count() > 0)
    {
      QWidget* page = this->Panels->widget(0);
      this->Panels->removeItem(0);
      page->deleteLater();
    }
    this->BuildPanels();
    this->Panels->setCurrentIndex(open);
  });
  form->addRow("actor", choice);
  // the accuracy budget (vtkFXFrameReport): every mode=auto picks within it
  auto* tolerance = new QDoubleSpinBox;
  tolerance->setObjectName("scene.tolerance");
  tolerance->setRange(0.0, 1.0);
  tolerance->setDecimals(5);
  tolerance->setSingleStep(1.0 / 255.0);
  tolerance->setValue(vtkFXFrameReport::ToleranceFor(this->Built.Renderer));
  tolerance->setToolTip("the accuracy budget in colour units (1/255 = 0.00392: one 8-bit level); "
                        "0: every exact method");
  QObject::connect(
    tolerance, QOverload<double>::of(&QDoubleSpinBox::valueChanged), [this](double v) {
      vtkFXFrameReport::For(this->Built.Renderer)->SetTolerance(v);
      this->View->renderWindow()->Render();
      this->View->update();
    });
  form->addRow("tolerance", tolerance);
  // what the last frame chose within it, for each actor and effect
  this->Choices = new QLabel;
  this->Choices->setObjectName("scene.choices");
  this->Choices->setWordWrap(true);
  this->Choices->setTextFormat(Qt::PlainText);
  form->addRow("chosen", this->Choices);
  this->ShowChoices();
  this->Panels->addItem(Scrolled(actors), "scene");

  for (const Description& effect : EffectDescriptions())
  {
    PanelState& state = this->EffectStates[this->Actor][effect.Name];
    this->Panels->addItem(Scrolled(this->BuildPanel(effect, state, false)),
      QString::fromStdString("effect: " + effect.Name));
  }
  for (const Description& pass : PassDescriptions())
  {
    this->Panels->addItem(Scrolled(this->BuildPanel(pass, this->PassStates[pass.Name], true)),
      QString::fromStdString("pass: " + pass.Name));
  }
}

//------------------------------------------------------------------------------
QWidget* ViewerWindow::BuildPanel(const Description& description, PanelState& state, bool isPass)
{
  auto* panel = new QWidget;
  panel->setObjectName(QString::fromStdString(description.Name));
  auto* layout = new QVBoxLayout(panel);
  auto* summary = new QLabel(QString::fromStdString(description.Summary));
  summary->setWordWrap(true);
  layout->addWidget(summary);
  auto* enabled = new QCheckBox(isPass ? "on the renderer" : "on the actor");
  enabled->setObjectName(QString::fromStdString(description.Name + ".enabled"));
  enabled->setChecked(state.Enabled);
  QObject::connect(
    enabled, &QCheckBox::toggled, [this, &state, name = description.Name, isPass](bool on) {
      state.Enabled = on;
      if (!isPass && on)
      {
        auto& order = this->EffectOrder[this->Actor];
        if (std::find(order.begin(), order.end(), name) == order.end())
        {
          order.push_back(name); // a newly switched-on effect composes last
        }
      }
      this->Changed();
    });
  layout->addWidget(enabled);
  auto* form = new QFormLayout;
  for (const ParameterDescription& p : description.Parameters)
  {
    QWidget* control = this->BuildControl(description, p.Key, state);
    control->setToolTip(QString::fromStdString(p.Help + " (default " + p.Default + ")"));
    form->addRow(QString::fromStdString(p.Key), control);
  }
  layout->addLayout(form);
  layout->addStretch(1);
  return panel;
}

//------------------------------------------------------------------------------
QWidget* ViewerWindow::BuildControl(
  const Description& description, const std::string& key, PanelState& state)
{
  const ParameterDescription& p = *description.Find(key);
  const std::string name = description.Name + "." + key;
  const std::string* given = state.Given.Find(key);
  const std::string initial = given ? *given : p.HasValueDefault() ? p.Default : std::string();
  auto set = [this, &state, key](const std::string& value) {
    SetGiven(state.Given, key, value);
    this->Changed();
  };
  // a text field (lists of numbers, file names): its value on editing, unset when emptied;
  // `apply` (if given) gets what editing does, for another control to call
  auto textField = [&](std::function<void()>* apply) {
    auto* text = new QLineEdit(QString::fromStdString(given ? *given : ""));
    text->setObjectName(QString::fromStdString(name));
    text->setPlaceholderText(QString::fromStdString(p.Default));
    std::function<void()> edited = [text, set, key, &state, this]() {
      const std::string value = text->text().toStdString();
      if (value.empty())
      {
        Unset(state.Given, key);
        this->Changed();
        return;
      }
      set(value);
    };
    QObject::connect(text, &QLineEdit::editingFinished, edited);
    if (apply)
    {
      *apply = edited;
    }
    return text;
  };

  switch (p.Type)
  {
    case ParameterType::Flag:
    {
      auto* box = new QCheckBox;
      box->setObjectName(QString::fromStdString(name));
      box->setChecked(initial == "1");
      QObject::connect(box, &QCheckBox::toggled, [set](bool on) { set(on ? "1" : "0"); });
      return box;
    }
    case ParameterType::Choice:
    {
      auto* list = new QComboBox;
      list->setObjectName(QString::fromStdString(name));
      for (const std::string& c : p.Choices)
      {
        list->addItem(QString::fromStdString(c));
      }
      list->setCurrentText(QString::fromStdString(initial));
      QObject::connect(list, &QComboBox::currentTextChanged,
        [set](const QString& text) { set(text.toStdString()); });
      return list;
    }
    case ParameterType::Color:
    {
      auto* button = new QPushButton;
      button->setObjectName(QString::fromStdString(name));
      std::array<double, 3> rgb{ 1, 1, 1 };
      if (!initial.empty())
      {
        rgb = ParseVector3(initial, name, 0.0, 1.0);
      }
      Paint(button, rgb, initial.empty());
      QObject::connect(button, &QPushButton::clicked, [button, set, this]() {
        const QColor c = QColorDialog::getColor(Qt::white, this, "colour");
        if (c.isValid())
        {
          const std::array<double, 3> rgb{ c.redF(), c.greenF(), c.blueF() };
          Paint(button, rgb, false);
          set(Format(rgb[0]) + "," + Format(rgb[1]) + "," + Format(rgb[2]));
        }
      });
      return button;
    }
    case ParameterType::Numbers:
      return textField(nullptr);
    case ParameterType::File:
    {
      // the path typed, or chosen: an image file for the texture effects
      auto* row = new QWidget;
      auto* layout = new QHBoxLayout(row);
      layout->setContentsMargins(0, 0, 0, 0);
      std::function<void()> apply;
      QLineEdit* text = textField(&apply);
      auto* browse = new QPushButton("...");
      browse->setObjectName(QString::fromStdString(name + ".browse"));
      QObject::connect(browse, &QPushButton::clicked, [text, apply, this]() {
        const QString file = QFileDialog::getOpenFileName(this, "image", text->text(),
          "Images (*.png *.jpg *.jpeg *.exr *.tif *.tiff *.hdr);;All files (*)");
        if (!file.isEmpty())
        {
          text->setText(file);
          apply();
        }
      });
      layout->addWidget(text, 1);
      layout->addWidget(browse);
      return row;
    }
    case ParameterType::Number:
    case ParameterType::Integer:
      break;
  }

  // A slider over the useful range [Min, SliderMax] and a spin box over the
  // whole range [Min, Max], kept in step.
  const bool integer = p.Type == ParameterType::Integer;
  auto* row = new QWidget;
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* slider = new QSlider(Qt::Horizontal);
  slider->setObjectName(QString::fromStdString(name + ".slider"));
  QAbstractSpinBox* spinBox = nullptr;
  const double low = p.Min, high = std::max(p.Min, std::min(p.Max, p.SliderMax));
  const double value = initial.empty() ? p.Min : ParseNumber(initial, name, -1e300, 1e300);
  auto toSlider = [low, high](double v) {
    return high > low ? static_cast<int>(std::lround(
                          (std::min(std::max(v, low), high) - low) / (high - low) * SliderSteps))
                      : 0;
  };
  slider->setRange(0, SliderSteps);
  slider->setValue(toSlider(value));
  if (integer)
  {
    auto* box = new QSpinBox;
    box->setRange(static_cast<int>(p.Min), static_cast<int>(std::min(p.Max, 2.0e9)));
    box->setValue(static_cast<int>(value));
    spinBox = box;
    QObject::connect(box, QOverload<int>::of(&QSpinBox::valueChanged), [=](int v) {
      QSignalBlocker block(slider);
      slider->setValue(toSlider(v));
      set(std::to_string(v));
    });
    QObject::connect(slider, &QSlider::valueChanged, [=](int s) {
      box->setValue(static_cast<int>(std::lround(low + (high - low) * s / SliderSteps)));
    });
  }
  else
  {
    auto* box = new QDoubleSpinBox;
    const double step = (high - low) / 100;
    // enough decimals to show the value given (a tolerance of 9e-4 is not 0.001)
    int decimals = p.Max - p.Min <= 1 ? 3 : 2;
    auto shows = [value](int d) {
      const double scale = std::pow(10.0, d);
      return std::abs(std::round(value * scale) / scale - value) <= 1e-12 * std::abs(value);
    };
    while (decimals < 6 && !shows(decimals))
    {
      ++decimals;
    }
    box->setDecimals(decimals);
    // A default in words ("the actor's") is the value below the minimum,
    // shown as "default" (Qt's special value): choosing it unsets the parameter.
    const bool wordDefault = initial.empty();
    const double unset = p.Min - step;
    box->setRange(wordDefault ? unset : p.Min, std::min(p.Max, 1e12));
    if (wordDefault)
    {
      box->setSpecialValueText("default");
    }
    box->setSingleStep(step);
    box->setValue(wordDefault ? unset : value);
    box->setKeyboardTracking(false); // a typed number applies on Enter, not per keystroke
    spinBox = box;
    QObject::connect(
      box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), [=, &state](double v) {
        QSignalBlocker block(slider);
        slider->setValue(toSlider(v));
        if (wordDefault && v <= unset)
        {
          Unset(state.Given, key);
          this->Changed();
          return;
        }
        set(Format(v));
      });
    QObject::connect(slider, &QSlider::valueChanged,
      [=](int s) { box->setValue(low + (high - low) * s / SliderSteps); });
  }
  spinBox->setObjectName(QString::fromStdString(name));
  layout->addWidget(slider, 1);
  layout->addWidget(spinBox);
  return row;
}

//------------------------------------------------------------------------------
void ViewerWindow::ShowChoices()
{
  if (!this->Choices)
  {
    return;
  }
  vtkFXFrameReport* report = vtkFXFrameReport::Find(this->Built.Renderer);
  QString text;
  for (int i = 0; report && i < report->GetNumberOfEntries(); ++i)
  {
    // the actor by its number in the scene list
    int number = 0;
    for (size_t a = 0; a < this->Built.Actors.size(); ++a)
    {
      number =
        this->Built.Actors[a] == report->GetSubjectObject(i) ? static_cast<int>(a) + 1 : number;
    }
    const double bound = report->GetErrorBound(i);
    text += QString("%1%2: %3: %4 (bound %5)")
              .arg(text.isEmpty() ? "" : "\n")
              .arg(number)
              .arg(report->GetWhat(i))
              .arg(report->GetMode(i))
              .arg(bound == HUGE_VAL ? QString("unknown") : QString::number(bound, 'g', 2));
  }
  this->Choices->setText(text.isEmpty() ? QString("(no effect chooses a method)") : text);
}

//------------------------------------------------------------------------------
void ViewerWindow::Changed()
{
  const std::string problem = this->Apply();
  this->Problem->setText(QString::fromStdString(problem));
}

//------------------------------------------------------------------------------
std::string ViewerWindow::Apply()
{
  std::string problem;
  try
  {
    // The selected actor's effects, in composition order, from their panels.
    vtkActor* actor = this->Built.Actors[this->Actor];
    std::vector<vtkSmartPointer<vtkFXEffect>> effects;
    std::vector<NamedParameters> allEffects;
    for (size_t a = 0; a < this->EffectStates.size(); ++a)
    {
      for (const std::string& name : this->EffectOrder[a])
      {
        const PanelState& state = this->EffectStates[a][name];
        if (!state.Enabled)
        {
          continue;
        }
        NamedParameters given = state.Given;
        given.Name = name;
        CheckParameters(FindDescription("--effect", name), given, "--effect");
        allEffects.push_back(given);
        if (static_cast<int>(a) == this->Actor)
        {
          effects.push_back(FindDescription("--effect", name).Make(given, actor->GetProperty()));
          PrepareActorForEffect(given, effects.back(), actor); // translucent-body: translucent, ...
        }
      }
    }
    ConnectSphereShadows(this->Built, effects); // the scene's impostors cast
    vtkFXEffectStack* stack = vtkFXEffectStack::For(actor);
    stack->RemoveAllEffects();
    for (const auto& effect : effects)
    {
      stack->AddEffect(effect);
    }
    std::vector<NamedParameters> passes;
    for (const Description& pass : PassDescriptions())
    {
      const PanelState& state = this->PassStates[pass.Name];
      if (state.Enabled)
      {
        NamedParameters given = state.Given;
        given.Name = pass.Name;
        CheckParameters(pass, given, "--pass");
        passes.push_back(given);
      }
    }
    InstallPasses(this->Built, passes, allEffects);
  }
  catch (const UsageError& error)
  {
    problem = error.what();
  }
  this->View->renderWindow()->Render();
  this->View->update();
  return problem;
}
}
