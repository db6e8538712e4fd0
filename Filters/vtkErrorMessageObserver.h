// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkErrorMessageObserver
 * @brief   Keeps the first error message, and the warnings, that an observed object reports.
 *
 * Observing vtkCommand::ErrorEvent stops VTK from printing the message with its file, line and
 * object prefix; this observer keeps the text after that prefix so that a tool can print one clear
 * line, and a test can check what was said. Attach it with
 * `object->AddObserver(vtkCommand::ErrorEvent, observer)` (and WarningEvent for warnings).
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

  /// The message of VTK's error text: what follows "): " on its first line, without the newline.
  static std::string StripPrefix(const std::string& text);

protected:
  vtkErrorMessageObserver() = default;
  ~vtkErrorMessageObserver() override = default;

  std::string ErrorMessage;
  std::vector<std::string> Warnings;

private:
  vtkErrorMessageObserver(const vtkErrorMessageObserver&) = delete;
  void operator=(const vtkErrorMessageObserver&) = delete;
};

#endif
