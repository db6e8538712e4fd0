// SPDX-License-Identifier: BSD-3-Clause
#include "OFFWriting.h"

#include "vtkCellArray.h"
#include "vtkPolyData.h"

#include <fstream>
#include <iomanip>

namespace meshskeleton
{
namespace synthetic
{

bool WriteOFFFile(vtkPolyData* mesh, const std::string& fileName)
{
  std::ofstream out(fileName);
  out << "OFF\n" << mesh->GetNumberOfPoints() << " " << mesh->GetNumberOfPolys() << " 0\n";
  out << std::setprecision(9);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  vtkIdType size;
  const vtkIdType* ids;
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfPolys(); ++cell)
  {
    mesh->GetPolys()->GetCellAtId(cell, size, ids);
    out << size;
    for (vtkIdType k = 0; k < size; ++k)
    {
      out << " " << ids[k];
    }
    out << "\n";
  }
  out.close();
  return static_cast<bool>(out);
}

} // namespace synthetic
} // namespace meshskeleton
