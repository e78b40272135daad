/**
 * @class   vtkPointGILASReader
 * @brief   Reads ASPRS LAS/LAZ LiDAR files (LAS 1.0-1.4, point formats 0-10).
 *
 * Decoding is done by laspy (with the lazrs LAZ backend) in the project's venv:
 * the reader runs Filters/pointgi_las2vtk.py --stream in that Python
 * (POINTGI_PYTHON and POINTGI_LAS2VTK override the build-time paths), which
 * sends the points in chunks of a million (laspy's chunk_iterator) through a
 * pipe; each chunk goes straight into the output's arrays and moves the
 * progress bar (ParaView's, for File > Open). No temporary file is written.
 * The decoder is a separate process so that ParaView's own Python stays out of
 * the way (Debian's ParaView 5.11 Python-algorithm decorators fail under
 * Python 3.11: `inspect.getargspec` is gone); it works the same in the GUI,
 * pvpython, pvserver and the CLI. Aborting the read (AbortExecute) stops the
 * decoder. COPC files are read by level of detail, coarsest first (COPCMaxLevel), and
 * can give their coarse levels first and the rest later (COPCFirstPoints).
 *
 * Output: vtkPolyData with double-precision points (the file's scaled
 * coordinates, georeferenced values kept), one vertex cell per point, point
 * arrays RGB (unsigned char x3; only for formats with colour), Intensity
 * (unsigned short), Classification, ReturnNumber, NumberOfReturns (unsigned
 * char), field data LASScale, LASOffset, LASPointFormat, LASVersion and,
 * when the file declares a coordinate reference system, the string arrays
 * "CRS" (the OGC WKT of the file's WKT VLR verbatim; else from its GeoTIFF
 * keys: WKT via pyproj when installed, otherwise "EPSG:<code>" or the
 * GeoTIFF citation) and "CRSSource" (which record it came from).
 * Unreadable, corrupt or truncated files give an error naming the file and the
 * cause (GetLastErrorMessage()) and an empty output.
 */
#ifndef vtkPointGILASReader_h
#define vtkPointGILASReader_h

#include "PointGIFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for the background read
#include <string> // for error message

class POINTGIFILTERS_EXPORT vtkPointGILASReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPointGILASReader* New();
  vtkTypeMacro(vtkPointGILASReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /**
   * COPC files (Cloud Optimized Point Cloud, octree-ordered LAZ): read the levels of detail
   * 0 .. COPCMaxLevel only, coarsest first (-1, the default: every level). The output then
   * has a point array COPCLevel (each point's level; the points are in level order, so any
   * first k are an even subset) and field data COPCPoints (the file's point count).
   * Ignored for other LAS/LAZ files.
   */
  vtkSetClampMacro(COPCMaxLevel, int, -1, 64);
  vtkGetMacro(COPCMaxLevel, int);

  /**
   * COPC files: the first picture from the coarse levels. Above this many points (0, the
   * default here: never), an update outputs the coarsest levels that hold at most this
   * many points (at least level 0; the counts come from the octree's hierarchy before
   * any point is decoded) as soon as they are decoded, and the remaining levels are read by a
   * background thread; GetCOPCRefinementState() says how far it is, and RefineCOPC()
   * makes the next update output every level. ParaView's GUI sets 1,000,000 on the
   * readers it creates and refines by itself (pqPointGIProgressiveBehavior); pvpython
   * scripts get the whole file unless they set it. Changing FileName, COPCMaxLevel or
   * this stops a background read. Ignored for other LAS/LAZ files.
   */
  vtkSetClampMacro(COPCFirstPoints, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(COPCFirstPoints, vtkIdType);

  /**
   * 0: the output holds every level that was asked for (nothing pending); 1: it holds the
   * coarse levels and the rest is being read; 2: the rest is read (or failed): RefineCOPC.
   */
  int GetCOPCRefinementState();

  /**
   * Waits for the background read of the remaining COPC levels, if any, and marks the
   * reader modified so that the next update outputs them (or reports why they failed).
   * Nothing when nothing is pending.
   */
  void RefineCOPC();

  /// 1 when the name ends in .las or .laz (case-insensitive).
  static int CanReadFile(const char* fname);

  /// Message of the last failure ("" after a success).
  const char* GetLastErrorMessage() const { return this->LastError.c_str(); }

protected:
  vtkPointGILASReader();
  ~vtkPointGILASReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  int COPCMaxLevel = -1;
  vtkIdType COPCFirstPoints = 0;
  std::string LastError;

  struct Refinement; // a COPC file's remaining levels, read in the background
  std::unique_ptr<Refinement> Pending;
  std::string SettingsKey() const;

private:
  vtkPointGILASReader(const vtkPointGILASReader&) = delete;
  void operator=(const vtkPointGILASReader&) = delete;
};

#endif
