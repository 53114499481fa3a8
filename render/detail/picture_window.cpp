// Off-screen VTK window on OSMesa and PNG output; see picture_window.hpp.
#include "picture_window.hpp"

#include "base/atomic_file.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkErrorCode.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWeakPointer.h>
#include <vtkWindowToImageFilter.h>

#include <stdexcept>
#include <utility>
#include <vector>

namespace dsph::render::detail {

namespace {

// Collects the messages of VTK's ErrorEvent instead of letting VTK print them, so they
// can go into the exception. Stops watching on destruction (objects may outlive it).
class ErrorCollector {
public:
  ErrorCollector() {
    callback_->SetCallback(&ErrorCollector::on_error);
    callback_->SetClientData(this);
  }
  ~ErrorCollector() {
    for (auto& [object, tag] : watched_) {
      if (object != nullptr) {
        object->RemoveObserver(tag);
      }
    }
  }
  ErrorCollector(const ErrorCollector&) = delete;
  ErrorCollector& operator=(const ErrorCollector&) = delete;

  void watch(vtkObject* object) {
    watched_.emplace_back(object, object->AddObserver(vtkCommand::ErrorEvent, callback_));
  }
  bool any() const { return !messages_.empty(); }
  const std::string& messages() const { return messages_; }

private:
  static void on_error(vtkObject*, unsigned long, void* self, void* message) {
    auto* collector = static_cast<ErrorCollector*>(self);
    if (!collector->messages_.empty()) {
      collector->messages_ += "; ";
    }
    collector->messages_ += message != nullptr ? static_cast<const char*>(message) : "error";
  }
  vtkNew<vtkCallbackCommand> callback_;
  std::vector<std::pair<vtkWeakPointer<vtkObject>, unsigned long>> watched_;
  std::string messages_;
};

bool all_black(vtkImageData* image) {
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  if (pixels == nullptr) {
    return true;
  }
  const unsigned char* p = pixels->GetPointer(0);
  const vtkIdType n = pixels->GetNumberOfValues();
  for (vtkIdType i = 0; i < n; ++i) {
    if (p[i] != 0) {
      return false;
    }
  }
  return true;
}

} // namespace

PictureWindow::PictureWindow(int width, int height) : context_(width, height) {
  window_ = vtkGenericOpenGLRenderWindow::New();
  window_->SetSize(width, height);
  window_->SetOffScreenRendering(1);
  window_->SetMultiSamples(0); // exact colours: no blending at edges
  window_->SetIsCurrent(true); // the OSMesa context is current already
  window_->SetReadyForRendering(true);
}

PictureWindow::~PictureWindow() {
  if (window_ != nullptr) {
    window_->Finalize();
    window_->Delete();
  }
}

void PictureWindow::write_png(const std::string& path) {
  AtomicFile file(path); // fails fast on a missing folder

  ErrorCollector errors;
  errors.watch(window_);
  window_->Render();
  if (errors.any()) {
    throw std::runtime_error("render: cannot draw '" + path + "': " + errors.messages());
  }

  vtkNew<vtkWindowToImageFilter> grab;
  errors.watch(grab);
  grab->SetInput(window_);
  grab->ReadFrontBufferOff();
  grab->SetInputBufferTypeToRGB();
  grab->Update();
  if (errors.any() || all_black(grab->GetOutput())) {
    throw std::runtime_error("render: cannot draw '" + path +
                             "': the picture came out blank, OpenGL through OSMesa failed" +
                             (errors.any() ? ": " + errors.messages() : std::string()));
  }

  vtkNew<vtkPNGWriter> writer;
  errors.watch(writer);
  writer->SetFileName(file.temporary_path().c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (errors.any() || writer->GetErrorCode() != vtkErrorCode::NoError) {
    std::string why = errors.messages();
    if (why.empty()) {
      why = vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode());
    }
    throw std::runtime_error("render: cannot write '" + path + "': " + why);
  }
  file.commit();
}

} // namespace dsph::render::detail
