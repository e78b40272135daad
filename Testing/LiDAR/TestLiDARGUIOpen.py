"""File > Open in the ParaView GUI (issue 7): run inside the GUI process by
`paraview --script=TestLiDARGUIOpen.py --exit` (check_lidar_gui.cmake).

The GUI's File > Open asks the proxy manager's reader factory which reader fits
the chosen file; this script asks the same factory, in the GUI process with the
plugin loaded, about the Autzen .laz tile: it must pick PointGILASReader and the
reader must deliver the tile's 110,000 points. The result goes to the file named
by POINTGI_GUI_RESULT (the GUI's exit code does not report script errors).
"""
import os

result = os.environ["POINTGI_GUI_RESULT"]
try:
    from paraview.simple import LoadPlugin, OpenDataFile
    import paraview.servermanager as sm

    LoadPlugin(os.environ["POINTGI_PLUGIN"], remote=False, ns=globals())
    tile = os.environ["POINTGI_TILE"]
    factory = sm.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    can = factory.CanReadFile(tile, sm.ActiveConnection.Session)
    name = factory.GetReaderName() if can else ""
    reader = OpenDataFile(tile)
    reader.UpdatePipeline()
    points = reader.GetDataInformation().GetNumberOfPoints()
    ok = can and name == "PointGILASReader" and reader.GetXMLName() == "PointGILASReader" and points == 110000
    with open(result, "w") as f:
        f.write("%s reader=%s opened=%s points=%d\n" % ("ok" if ok else "FAILED:", name,
                                                        reader.GetXMLName(), points))
except Exception as e:  # reported through the result file
    with open(result, "w") as f:
        f.write("FAILED: %r\n" % (e,))
