/**
 * @class   vtkFXOffscreenRenderWindow
 * @brief   A render window that draws headless, with no X server, through
 *          EGL or OSMesa.
 *
 * Debian's VTK 9.1 is built with X only: vtkOSOpenGLRenderWindow does not exist
 * and a plain vtkRenderWindow needs a display. This window is a
 * vtkGenericOpenGLRenderWindow that owns an OSMesa context (core profile,
 * llvmpipe on Mesa) and answers VTK's context questions itself (make current,
 * is current, supports OpenGL, is direct). Use it wherever a vtkRenderWindow
 * is expected:
 *
 * @code
 * vtkSmartPointer<vtkRenderWindow> window = vtkFXOffscreenRenderWindow::NewHeadless();
 * window->AddRenderer(renderer);
 * window->SetSize(512, 512);
 * window->Render();
 * @endcode
 *
 * NewHeadless() returns VTK's own off-screen window where VTK was built with
 * native OSMesa or EGL support, and this class otherwise.
 *
 * Backends (SetBackend, or the environment variable VTKFX_HEADLESS=auto|egl|osmesa
 * for windows left at Auto):
 * - EGL: an EGL context without X, drawing into a pbuffer of the window's
 *   size: through the device platform on a GPU (the first EGL device that is
 *   not Mesa's software one: NVIDIA's driver), else Mesa's surfaceless
 *   platform (llvmpipe, or the GPU Mesa drives), else Mesa's software device.
 *   libEGL.so.1 is loaded at run time: a machine without it gets an error,
 *   not a program that does not start.
 * - OSMesa: Mesa's off-screen library (gone from Mesa 25.1 on; Debian 12 and
 *   13 still ship it). Present only where vtkfx was built with it (HasOSMesa).
 * - Auto (default): EGL where a context can be made, else OSMesa.
 * One backend a process: GL's entry points are process-wide pointers (GLEW's
 * or glad's), so every headless window of a process uses the backend of its
 * first one; asking a later window for the other is an error naming both. GetBackendInUse says
 * which one a window got, GetDisplayDescription which EGL display.
 *
 * What it expects (VTK 9.1 to 9.3, whose GLEW Debian builds for GLX; from VTK
 * 9.4 glad loads GL through the window's own loader and none of this applies):
 * - libOSMesa before libOpenGL/libGL in the process's symbol lookup order, and
 *   vtkfx's glXGetProcAddressARB before libGLX's. Linking vtkfx::Headless sets
 *   this up (see Module/Headless/CMakeLists.txt); the first render checks it.
 *   When it does not hold (for instance a Python process that loaded VTK's
 *   OpenGL library before vtkfxHeadless), or when GL cannot be loaded, Render()
 *   reports it once through vtkErrorMacro, naming the cause and the fix, and
 *   draws nothing; readback then gives zeros instead of touching GL.
 * - The process never draws in an X or Qt window as well: the redirection
 *   this window needs takes GLX's lookups over (link vtkfx::Effects alone for
 *   on-screen programs).
 * - Multisampling is off by default (SetMultiSamples(0)): dual depth peeling on
 *   llvmpipe needs it off.
 *
 * SetSize reallocates the OSMesa buffer; several windows may live in one
 * process, each with its own context. Readback works through the usual
 * vtkRenderWindow calls (GetRGBACharPixelData, GetRGBAPixelData,
 * GetZbufferData); for linear float colour use vtkFXFloatCapturePass.
 *
 * @sa vtkGenericOpenGLRenderWindow vtkFXFloatCapturePass
 */
#ifndef vtkFXOffscreenRenderWindow_h
#define vtkFXOffscreenRenderWindow_h

#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkfxHeadlessModule.h" // for the export macro

#include <string> // for the symbol-order report
#include <vector> // for the OSMesa colour buffer

class VTKFXHEADLESS_EXPORT vtkFXOffscreenRenderWindow : public vtkGenericOpenGLRenderWindow
{
public:
  static vtkFXOffscreenRenderWindow* New();
  vtkTypeMacro(vtkFXOffscreenRenderWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Backends
  {
    Auto = 0,  ///< EGL where a context can be made, else OSMesa
    EGL = 1,   ///< an EGL pbuffer (a GPU through the device platform, or Mesa's llvmpipe)
    OSMesa = 2 ///< Mesa's OSMesa (llvmpipe)
  };

  /**
   * A headless render window: VTK's own when it has native OSMesa or EGL,
   * a vtkFXOffscreenRenderWindow with `backend` otherwise. The caller owns
   * the reference.
   */
  static vtkRenderWindow* NewHeadless(int backend = Auto);

  ///@{
  /**
   * The backend this window asks for: Auto (default), EGL or OSMesa (see
   * the class description). Set before the first render; afterwards an error.
   */
  virtual void SetBackend(int backend);
  vtkGetMacro(Backend, int);
  /// "auto", "egl" or "osmesa".
  static const char* GetBackendAsString(int backend);
  /// The backend a name gives ("egl", "osmesa"; anything else: Auto).
  static int GetBackendFromString(const std::string& name);
  ///@}

  /// The backend the window draws with: Auto until its context exists.
  int GetBackendInUse() const { return this->BackendInUse; }
  /// The process's backend (that of its first headless context), or Auto.
  static int GetProcessBackend();
  /// Whether this build of vtkfx has the OSMesa backend.
  static bool HasOSMesa();
  /// "EGL, surfaceless, EGL 1.5", "EGL, device 0, EGL 1.5", "OSMesa" ("OSMesa (auto: EGL
  /// refused: CAUSE)" where auto could not use EGL), or empty before the context exists.
  std::string GetDisplayDescription();

  /**
   * Checks that GL calls from VTK reach OSMesa: glClear must resolve in
   * libOSMesa and glXGetProcAddressARB in libvtkfxHeadless. Returns true when
   * they do; otherwise fills `why` with the library found instead.
   */
  static bool CheckSymbolOrder(std::string& why);

  /**
   * True once the OSMesa context exists (after the first Render or
   * Initialize).
   */
  bool HasContext() const { return this->Context != nullptr; }

  /**
   * True when GL could not be set up (wrong symbol order, no context, GLEW
   * failure): the error was reported once and nothing is drawn.
   */
  bool GetGLFailed() const { return this->GLFailed; }
  /// The cause GetGLFailed's error named (empty while GL works): for callers whose VTK
  /// messages are off, as vedo turns them off.
  std::string GetGLFailureReason() const { return this->GLFailureReason; }

  /**
   * GL_VERSION and GL_RENDERER of the context (of the last one after
   * Finalize), empty before one exists.
   */
  std::string GetGLVersionString();

  ///@{
  /**
   * The context: created on the first Initialize/Render, made current by
   * MakeCurrent, destroyed by Finalize (and the destructor).
   */
  void Initialize() override;
  void Finalize() override;
  void MakeCurrent() override;
  bool IsCurrent() override;
  int SupportsOpenGL() override;
  vtkTypeBool IsDirect() override;
  void Render() override;
  void Frame() override;
  ///@}

  ///@{
  /**
   * Make this window's context current for a while and give the previous one
   * back: VTK frees an actor's GL resources of one window while another
   * renders (vtkOpenGLResourceFreeCallback). vtkOpenGLRenderWindow's default
   * leaves the freed window's context current, so the rest of the frame drew
   * into the wrong window (an actor in two headless windows came out black in
   * the second); vtkXOpenGLRenderWindow keeps a stack the same way.
   */
  void PushContext() override;
  void PopContext() override;
  ///@}

  ///@{
  /**
   * Readback. Without a working context (GetGLFailed) these fill zeros and
   * return 0 rather than call into GL, which would crash.
   */
  // (the defaults as vtkRenderWindow's: Python's wrappers read this class's)
  unsigned char* GetPixelData(int x, int y, int x2, int y2, int front, int right = 0) override;
  int GetPixelData(
    int x, int y, int x2, int y2, int front, vtkUnsignedCharArray* data, int right = 0) override;
  float* GetRGBAPixelData(int x, int y, int x2, int y2, int front, int right = 0) override;
  int GetRGBAPixelData(
    int x, int y, int x2, int y2, int front, vtkFloatArray* data, int right = 0) override;
  unsigned char* GetRGBACharPixelData(
    int x, int y, int x2, int y2, int front, int right = 0) override;
  int GetRGBACharPixelData(
    int x, int y, int x2, int y2, int front, vtkUnsignedCharArray* data, int right = 0) override;
  float* GetZbufferData(int x1, int y1, int x2, int y2) override;
  int GetZbufferData(int x1, int y1, int x2, int y2, float* z) override;
  int GetZbufferData(int x1, int y1, int x2, int y2, vtkFloatArray* buffer) override;
  ///@}

  /**
   * Resizes the window; the OSMesa buffer follows at the next MakeCurrent.
   */
  void SetSize(int width, int height) override;
  using Superclass::SetSize;

protected:
  vtkFXOffscreenRenderWindow();
  ~vtkFXOffscreenRenderWindow() override;

  /**
   * Loads GL for the context just made, once, and reports a failure once.
   * VTK 9.1 to 9.3 (GLEW): glewInit returns GLEW_ERROR_NO_GLX_DISPLAY (or
   * GLX_VERSION_11_ONLY) from its GLX half after it has loaded every GL
   * pointer, which VTK takes as a failure; this accepts those two results.
   * VTK 9.4 and later (glad): VTK's own loading through the loader the
   * constructor gave (SetOpenGLSymbolLoader: eglGetProcAddress or
   * OSMesaGetProcAddress), then a test for GL 3.2, which VTK 9.7 only warns
   * about.
   */
  void OpenGLInitContext() override;

private:
  vtkFXOffscreenRenderWindow(const vtkFXOffscreenRenderWindow&) = delete;
  void operator=(const vtkFXOffscreenRenderWindow&) = delete;

  bool CreateContext();
  bool CreateOSMesaContext();
  bool CreateEGLContext(bool report);
  void DestroyContext();
  void* CurrentContext() const; // the backend's current context
  bool BindBuffer();
  void ReportGLFailure(const std::string& cause);
  bool CanRead() const { return this->Context && this->Initialized && !this->GLFailed; }

  std::string GLVersion;    // GL_VERSION / GL_RENDERER, read once the context works
  std::string AutoFallback; // why EGL could not be used under auto, where OSMesa then drew
  int Backend = Auto;
  int BackendInUse = Auto;
  void* Context = nullptr;           // an OSMesaContext or an EGLContext
  void* Surface = nullptr;           // EGL: the pbuffer
  void* EGLConfiguration = nullptr;  // EGL: the pbuffer's configuration
  std::vector<unsigned char> Buffer; // RGBA8 colour buffer OSMesa draws into
  int BufferSize[2] = { 0, 0 };
  bool SymbolOrderChecked = false;
  bool GLFailed = false; // reported once; nothing is drawn or read back after
  std::string GLFailureReason;
  struct Current // what PushContext found current, for PopContext
  {
    void* Context;
    void* Buffer; // OSMesa's colour buffer, or the EGL surface
    int Width, Height;
  };
  std::vector<Current> ContextStack;
};

#endif
