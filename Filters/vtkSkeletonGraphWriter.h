// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkeletonGraphWriter
 * @brief   Writes a skeleton as a node/edge list for graph analysis: JSON (networkx's node-link
 *          layout) or two CSV tables.
 *
 * Nodes are the skeleton's points (id = point index) with position, radius (Radius), node_type
 * (NodeType: 0 interior, 1 end, 2 junction), segment (SegmentId) and component (ComponentId);
 * edges join consecutive points of a line, with branch (the line's BranchId) and length.
 * - JSON: `{"directed": false, "multigraph": false, "graph": {...}, "nodes": [...],
 *   "links": [...]}`, which `networkx.readwrite.json_graph.node_link_graph` reads as it is.
 * - CSV: FileName holds the nodes (`id,x,y,z,radius,node_type,segment,component`), and the file
 *   beside it with "-edges.csv" in place of ".csv" the edges (`source,target,branch,length`).
 * The format follows FileName's extension (.csv: CSV, otherwise JSON) unless Format names one.
 *
 * @sa vtkSkeletonWriter vtkSkeletonSWCWriter vtkSkeletonTGFWriter
 */
#ifndef vtkSkeletonGraphWriter_h
#define vtkSkeletonGraphWriter_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkSkeletonWriter.h"

class MESHSKELETONFILTERS_EXPORT vtkSkeletonGraphWriter : public vtkSkeletonWriter
{
public:
  static vtkSkeletonGraphWriter* New();
  vtkTypeMacro(vtkSkeletonGraphWriter, vtkSkeletonWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of Format.
  enum GraphFormats
  {
    FORMAT_FROM_EXTENSION = 0,
    JSON_NODE_LINK = 1,
    CSV_TABLES = 2
  };

  ///@{
  /// JSON or CSV, or (default) by the extension of FileName.
  vtkSetClampMacro(Format, int, FORMAT_FROM_EXTENSION, CSV_TABLES);
  vtkGetMacro(Format, int);
  void SetFormatToJSON() { this->SetFormat(JSON_NODE_LINK); }
  void SetFormatToCSV() { this->SetFormat(CSV_TABLES); }
  ///@}

  /// JSON or CSV, as Format and FileName decide.
  int GetFileFormat() override;

protected:
  vtkSkeletonGraphWriter() = default;
  ~vtkSkeletonGraphWriter() override = default;

  int Format = FORMAT_FROM_EXTENSION;

private:
  vtkSkeletonGraphWriter(const vtkSkeletonGraphWriter&) = delete;
  void operator=(const vtkSkeletonGraphWriter&) = delete;
};

#endif
