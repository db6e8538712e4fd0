// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkErrorMessageObserver
 * @brief   Keeps the first error message, and the warnings, that an observed object reports.
 *
 * Observing vtkCommand::ErrorEvent stops VTK from printing the message with its file, line and
 * object prefix; this observer keeps the text after that prefix so that a tool can print one clear
 * line, and a test can check what was said. Attach it with
 * `object->AddObserver(vtkCommand::ErrorEvent, observer)` (and WarningEvent for warnings).
 *
 * What VTK prints through its output window instead (objects nobody observes, such as the
 * internals of a reader) is caught too while CaptureOutputWindow is on: errors are kept as errors,
 * all other text as warnings. A message is kept as the first line of its text.
 */
#ifndef vtkErrorMessageObserver_h
#define vtkErrorMessageObserver_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkCommand.h"

#include <string> // For the messages
#include <vector> // For the warnings

class MESHSKELETONFILTERS_EXPORT vtkErrorMessageObserver : public vtkCommand
{
public:
  static vtkErrorMessageObserver* New();
  vtkBaseTypeMacro(vtkErrorMessageObserver, vtkCommand);

  void Execute(vtkObject* caller, unsigned long eventId, void* callData) override;

  /// True when an error was reported since the last Clear().
  bool HasError() const { return !this->ErrorMessage.empty(); }
  /// The first error reported since the last Clear(), without VTK's prefix; "" when none.
  const char* GetErrorMessage() const { return this->ErrorMessage.c_str(); }
  /// The first warning reported since the last Clear(); "" when none.
  const char* GetWarningMessage() const
  {
    return this->Warnings.empty() ? "" : this->Warnings.front().c_str();
  }
  /// All warnings since the last Clear(), in order.
  int GetNumberOfWarnings() const { return static_cast<int>(this->Warnings.size()); }
  const char* GetWarning(int index) const { return this->Warnings.at(index).c_str(); }
  /// Forget the messages.
  void Clear();

  /// The message of VTK's error text: the first line after the "ERROR: In file, line n" line,
  /// from what follows "): ", without the newline.
  static std::string StripPrefix(const std::string& text);

  ///@{
  /// While on, VTK's output window reports to this observer instead of printing; off restores the
  /// previous window. Off by default, and when the observer is destroyed.
  void SetCaptureOutputWindow(bool capture);
  bool GetCaptureOutputWindow() const { return this->PreviousOutputWindow != nullptr; }
  ///@}

protected:
  vtkErrorMessageObserver() = default;
  ~vtkErrorMessageObserver() override;

  std::string ErrorMessage;
  std::vector<std::string> Warnings;
  vtkObject* PreviousOutputWindow = nullptr;

private:
  vtkErrorMessageObserver(const vtkErrorMessageObserver&) = delete;
  void operator=(const vtkErrorMessageObserver&) = delete;
};

#endif
