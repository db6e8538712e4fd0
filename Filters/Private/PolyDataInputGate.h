// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PolyDataInputGate.h
 * @brief The check every vtkPolyData passes before the filters touch it (internal to
 *        MeshSkeleton::Filters).
 *
 * A vtkPolyData built by hand (from Python, say) or by a lax reader can hold a cell whose point
 * id is past its points, or cell arrays whose offsets do not fit their connectivity; VTK's own
 * filters then read out of bounds. The gate refuses such input, and non-finite coordinates, with
 * one line, so that the filter reports it through VTK's error mechanism and leaves empty outputs.
 */
#ifndef MeshSkeleton_PolyDataInputGate_h
#define MeshSkeleton_PolyDataInputGate_h

#include <string>

class vtkPolyData;

namespace meshskeleton
{

/// True when every cell of `input` (vertices, lines, polygons, strips) is well formed with point
/// ids in [0, points) and every coordinate is finite; otherwise false with `error` set.
bool CheckPolyDataInput(vtkPolyData* input, std::string& error);

} // namespace meshskeleton

#endif
