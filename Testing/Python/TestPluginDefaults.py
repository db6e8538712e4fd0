"""The plugin's defaults are the filters': every property of every MeshSkeleton proxy whose VTK
class has the matching Get method starts at the value of a freshly constructed object of that
class (the `meshskeleton` package), and every range domain spans the class's clamp range
(Get<Name>MinValue / MaxValue). The XML's values are written at build time from the filters
(ParaViewPlugin/WritePluginXML.cxx); this catches a literal written into the XML instead.

usage: pvbatch TestPluginDefaults.py PLUGIN_FILE   (with meshskeleton on PYTHONPATH)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

import meshskeleton  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import LoadPlugin  # noqa: E402

checks = Checks("TestPluginDefaults")
check = checks.check

LoadPlugin(sys.argv[1], remote=False, ns=globals())
proxy_manager = servermanager.ProxyManager().SMProxyManager
definitions = proxy_manager.GetProxyDefinitionManager()


def plugin_proxies():
    """(group, name) of the plugin's proxies: their names all start with MeshSkeleton."""
    for group in ("sources", "filters"):
        iterator = definitions.NewSingleGroupIterator(group)
        iterator.InitTraversal()
        while not iterator.IsDoneWithTraversal():
            if iterator.GetProxyName().startswith("MeshSkeleton"):
                yield group, iterator.GetProxyName()
            iterator.GoToNextItem()


def same(expected, actual):
    """A getter's value against a property element (booleans are 0/1 there, no string is "")."""
    if isinstance(expected, str) or expected is None:
        return (expected or "") == actual
    return expected == actual


def check_range(label, fresh, setting, prop):
    domain = prop.GetDomain("range")
    if domain is None or not hasattr(fresh, f"Get{setting}MinValue"):
        return
    for bound, value in (("Min", domain.GetMinimum(0)), ("Max", domain.GetMaximum(0))):
        expected = getattr(fresh, f"Get{setting}{bound}Value")()
        check(f"{label} range {bound.lower()}imum = Get{setting}{bound}Value()",
              same(expected, value), f"XML {value}, filter {expected}")


compared = 0
for group, name in plugin_proxies():
    proxy = proxy_manager.NewProxy(group, name)
    class_name = proxy.GetVTKClassName()
    fresh = getattr(meshskeleton, class_name, None)
    check(f"{name}: class {class_name} is in meshskeleton", fresh is not None)
    if fresh is None:
        continue
    fresh = fresh()
    iterator = proxy.NewPropertyIterator()
    iterator.Begin()
    while not iterator.IsAtEnd():
        prop, key = iterator.GetProperty(), iterator.GetKey()
        iterator.Next()
        command = prop.GetCommand() or ""
        if (not command.startswith("Set") or prop.GetInformationOnly()
                or not hasattr(prop, "GetElement") or prop.GetRepeatCommand()):
            continue
        setting = command[3:]
        if not hasattr(fresh, "Get" + setting):
            print(f"  (no Get{setting} on {class_name}: {name}.{key} not compared)")
            continue
        label = f"{name}.{key}"
        expected = getattr(fresh, "Get" + setting)()
        values = [prop.GetElement(i) for i in range(prop.GetNumberOfElements())]
        check(f"{label} default = {class_name}::Get{setting}()",
              len(values) == 1 and same(expected, values[0]), f"XML {values}, filter {expected}")
        check_range(label, fresh, setting, prop)
        compared += 1

# The plugin has 7 proxies with about 50 such properties: a broken iteration must not pass.
check("properties compared", compared >= 40, f"{compared} properties")
checks.finish()
