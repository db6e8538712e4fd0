// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkeletonGraphWriter.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSkeletonGraphWriter);

int vtkSkeletonGraphWriter::GetFileFormat()
{
  switch (this->Format)
  {
    case JSON_NODE_LINK:
      return JSON;
    case CSV_TABLES:
      return CSV;
    default:
      return FileFormatFromFileName(this->FileName) == CSV ? CSV : JSON;
  }
}

void vtkSkeletonGraphWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Format: "
     << (this->Format == JSON_NODE_LINK  ? "JSON"
            : this->Format == CSV_TABLES ? "CSV"
                                         : "from the extension")
     << "\n";
}
