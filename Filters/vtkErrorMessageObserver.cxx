// SPDX-License-Identifier: BSD-3-Clause
#include "vtkErrorMessageObserver.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkErrorMessageObserver);

std::string vtkErrorMessageObserver::StripPrefix(const std::string& text)
{
  std::string message = text;
  const std::size_t start = message.find("): ");
  if (start != std::string::npos)
  {
    message = message.substr(start + 3);
  }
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
