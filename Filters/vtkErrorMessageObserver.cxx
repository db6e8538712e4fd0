// SPDX-License-Identifier: BSD-3-Clause
#include "vtkErrorMessageObserver.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"

vtkStandardNewMacro(vtkErrorMessageObserver);

namespace
{

/// Hands what VTK would print to an observer, as the events the observer takes.
class vtkObserverOutputWindow : public vtkOutputWindow
{
public:
  static vtkObserverOutputWindow* New();
  vtkTypeMacro(vtkObserverOutputWindow, vtkOutputWindow);

  vtkErrorMessageObserver* Observer = nullptr;

  void DisplayText(const char* text) override { this->Forward(vtkCommand::WarningEvent, text); }
  void DisplayErrorText(const char* text) override { this->Forward(vtkCommand::ErrorEvent, text); }
  void DisplayWarningText(const char* text) override
  {
    this->Forward(vtkCommand::WarningEvent, text);
  }
  void DisplayGenericWarningText(const char* text) override
  {
    this->Forward(vtkCommand::WarningEvent, text);
  }
  void DisplayDebugText(const char*) override {}

private:
  void Forward(unsigned long event, const char* text)
  {
    if (this->Observer)
    {
      this->Observer->Execute(nullptr, event, const_cast<char*>(text));
    }
  }
};

vtkStandardNewMacro(vtkObserverOutputWindow);

} // namespace

vtkErrorMessageObserver::~vtkErrorMessageObserver()
{
  this->SetCaptureOutputWindow(false);
}

void vtkErrorMessageObserver::SetCaptureOutputWindow(bool capture)
{
  if (capture == this->GetCaptureOutputWindow())
  {
    return;
  }
  if (capture)
  {
    this->PreviousOutputWindow = vtkOutputWindow::GetInstance();
    this->PreviousOutputWindow->Register(nullptr);
    vtkNew<vtkObserverOutputWindow> window;
    window->Observer = this;
    vtkOutputWindow::SetInstance(window);
  }
  else
  {
    vtkOutputWindow::SetInstance(static_cast<vtkOutputWindow*>(this->PreviousOutputWindow));
    this->PreviousOutputWindow->UnRegister(nullptr);
    this->PreviousOutputWindow = nullptr;
  }
}

std::string vtkErrorMessageObserver::StripPrefix(const std::string& text)
{
  std::string message = text;
  // VTK's macros start with "ERROR: In file, line n" (or "Warning: ...") on a line of its own.
  if (message.compare(0, 4, "ERRO") == 0 || message.compare(0, 7, "Warning") == 0 ||
    message.compare(0, 14, "Generic Warnin") == 0)
  {
    const std::size_t newline = message.find('\n');
    message = newline == std::string::npos ? message : message.substr(newline + 1);
  }
  const std::size_t start = message.find("): ");
  if (start != std::string::npos && start < message.find('\n'))
  {
    message = message.substr(start + 3);
  }
  message = message.substr(0, message.find('\n'));
  while (
    !message.empty() && (message.back() == '\n' || message.back() == ' ' || message.back() == '\r'))
  {
    message.pop_back();
  }
  return message;
}

void vtkErrorMessageObserver::Execute(vtkObject*, unsigned long eventId, void* callData)
{
  const std::string text = callData ? static_cast<const char*>(callData) : "";
  if (eventId == vtkCommand::ErrorEvent && this->ErrorMessage.empty())
  {
    this->ErrorMessage = StripPrefix(text);
    if (this->ErrorMessage.empty())
    {
      this->ErrorMessage = "unknown error";
    }
  }
  else if (eventId == vtkCommand::WarningEvent)
  {
    this->Warnings.push_back(StripPrefix(text));
  }
}

void vtkErrorMessageObserver::Clear()
{
  this->ErrorMessage.clear();
  this->Warnings.clear();
}
