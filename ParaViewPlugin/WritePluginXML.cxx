// SPDX-License-Identifier: BSD-3-Clause
// WritePluginXML: writes one server-manager XML file of the plugin from its template
// (ParaViewPlugin/*.xml.in). Each line `<?include NAME?>` is replaced by the property snippet
// Properties/NAME, written once for all the proxies that have the property, and each `@Name@` by
// the value of Get<Name>() on a default-constructed object of the enclosing proxy's class, called
// through the plugin's client-server wrapping as ParaView calls it. So the XML's defaults and
// ranges are the filters' (which take theirs from the cores), and a renamed setting is renamed in
// its XML element only: there is no list of settings here.
//
// usage: WritePluginXML TEMPLATE SNIPPET_DIRECTORY OUTPUT
#include "MeshSkeleton_client_server.h"
#include "vtkClientServerInterpreter.h"
#include "vtkClientServerStream.h"
#include "vtkNew.h"
#include "vtkObjectBase.h"
#include "vtkSmartPointer.h"

#include <charconv>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

namespace
{

std::string ReadFile(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  if (!file)
  {
    throw std::runtime_error("cannot read '" + path + "'");
  }
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

/// `text` with each line `<?include NAME?>` replaced by the snippet file NAME, whose own
/// includes are expanded too.
std::string IncludeSnippets(const std::string& text, const std::string& snippetDirectory)
{
  static const std::regex include(R"([ \t]*<\?include ([^?]+)\?>[ \t]*\n)");
  std::string result;
  auto copied = text.cbegin();
  for (std::sregex_iterator match(text.cbegin(), text.cend(), include), end; match != end; ++match)
  {
    result.append(copied, (*match)[0].first);
    result +=
      IncludeSnippets(ReadFile(snippetDirectory + "/" + (*match)[1].str()), snippetDirectory);
    copied = (*match)[0].second;
  }
  result.append(copied, text.cend());
  return result;
}

/// A number as the XML states it: integers and booleans in decimal, doubles in the shortest form
/// that reads back as the same double (so that the proxy's default equals the filter's exactly).
std::string FormatValue(const vtkClientServerStream& reply)
{
  switch (reply.GetArgumentType(0, 0))
  {
    case vtkClientServerStream::float64_value:
    {
      double value = 0.0;
      reply.GetArgument(0, 0, &value);
      char text[32];
      const auto written = std::to_chars(text, text + sizeof(text), value);
      return std::string(text, written.ptr);
    }
    case vtkClientServerStream::bool_value:
    {
      bool value = false;
      reply.GetArgument(0, 0, &value);
      return value ? "1" : "0";
    }
    default:
    {
      long long value = 0;
      if (!reply.GetArgument(0, 0, &value))
      {
        throw std::runtime_error("not a number");
      }
      return std::to_string(value);
    }
  }
}

/// Values of the getters of default-constructed objects of the wrapped classes.
class DefaultValues
{
public:
  DefaultValues() { MeshSkeleton_client_server_initialize(this->Interpreter); }

  std::string Get(const std::string& className, const std::string& name)
  {
    const std::string method = "Get" + name;
    vtkObjectBase* object = this->Object(className);
    vtkClientServerStream call;
    call << vtkClientServerStream::Invoke << object << method.c_str() << vtkClientServerStream::End;
    vtkClientServerStream reply;
    if (!this->Interpreter->CallCommandFunction(
          className.c_str(), object, method.c_str(), call, reply) ||
      reply.GetCommand(0) != vtkClientServerStream::Reply || reply.GetNumberOfArguments(0) != 1)
    {
      throw std::runtime_error(className + " has no wrapped " + method + "()");
    }
    try
    {
      return FormatValue(reply);
    }
    catch (const std::runtime_error& error)
    {
      throw std::runtime_error(className + "::" + method + "(): " + error.what());
    }
  }

private:
  vtkObjectBase* Object(const std::string& className)
  {
    vtkSmartPointer<vtkObjectBase>& object = this->Objects[className];
    if (!object)
    {
      object.TakeReference(this->Interpreter->NewInstance(className.c_str()));
      if (!object)
      {
        throw std::runtime_error("cannot create a " + className);
      }
    }
    return object;
  }

  vtkNew<vtkClientServerInterpreter> Interpreter;
  std::map<std::string, vtkSmartPointer<vtkObjectBase>> Objects; // released before Interpreter
};

/// `text` with each `@Name@` replaced by the default Get<Name>() of the class of the SourceProxy
/// it is in.
std::string FillValues(const std::string& text, DefaultValues& defaults)
{
  static const std::regex token(R"(<SourceProxy\b[^>]*?\bclass="([^"]+)\"|@([A-Za-z]\w*)@)");
  std::string result;
  std::string className;
  auto copied = text.cbegin();
  for (std::sregex_iterator match(text.cbegin(), text.cend(), token), end; match != end; ++match)
  {
    result.append(copied, (*match)[0].first);
    copied = (*match)[0].second;
    if ((*match)[1].matched)
    {
      className = (*match)[1].str();
      result += (*match)[0].str();
    }
    else if (className.empty())
    {
      throw std::runtime_error("@" + (*match)[2].str() + "@ outside a SourceProxy");
    }
    else
    {
      result += defaults.Get(className, (*match)[2].str());
    }
  }
  result.append(copied, text.cend());
  return result;
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::cerr << "usage: WritePluginXML TEMPLATE SNIPPET_DIRECTORY OUTPUT\n";
    return 2;
  }
  try
  {
    DefaultValues defaults;
    const std::string xml = FillValues(IncludeSnippets(ReadFile(argv[1]), argv[2]), defaults);
    std::ofstream output(argv[3], std::ios::binary);
    output << xml;
    output.close();
    if (!output)
    {
      throw std::runtime_error(std::string("cannot write '") + argv[3] + "'");
    }
  }
  catch (const std::exception& error)
  {
    std::cerr << "WritePluginXML: " << argv[1] << ": " << error.what() << "\n";
    return 1;
  }
  return 0;
}
