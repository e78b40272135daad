<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="PointGILASReader" class="vtkPointGILASReader" label="LAS/LAZ LiDAR reader">
      <Documentation
        short_help="Reads ASPRS LAS/LAZ LiDAR point clouds (LAS 1.0-1.4, point formats 0-10)."
        long_help="LAS/LAZ files decoded by laspy + lazrs (installed by ./pointgi setup into the project's venv).">
        Output: polydata with double-precision points (georeferenced coordinates kept), one vertex
        per point, point arrays RGB (unsigned char, from LAS 16-bit colour), Intensity,
        Classification, ReturnNumber, NumberOfReturns. Corrupt or truncated files give an error
        naming the cause. Follow with "PointGI Estimate Normals" to get Normals, radius and albedo
        for the Point Cloud GI representation.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The LAS or LAZ file.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="COPCMaxLevel" label="COPC Max Level" command="SetCOPCMaxLevel"
                         number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="64"/>
        <Documentation>
          For COPC files (Cloud Optimized Point Cloud: LAZ in octree order), read the levels
          of detail 0 to this one only, coarsest first: level 0 is a few points spread over
          the whole cloud, each level about four to eight times more. -1 (default): every
          level, the whole cloud. The output's COPCLevel array holds each point's level; its
          field data COPCPoints the file's point count. Other LAS/LAZ files ignore it.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="COPCFirstPoints" label="COPC First Points" command="SetCOPCFirstPoints"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          For COPC files with more points than this: output the coarsest levels that hold at
          most this many points (at least level 0) as soon as they are read, for a first
          picture in seconds, and
          read the other levels in the background; the picture is then refined with every
          level. 0 (default in scripts): read every level before the first update. The ParaView
          GUI sets 1,000,000 on the LAS/LAZ readers it opens and refines by itself; a pvpython
          script refines with RefineCOPC (see COPCRefinementState).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="COPCRefinementState" command="GetCOPCRefinementState" information_only="1"
                         number_of_elements="1" default_values="0" panel_visibility="never">
        <Documentation>
          0: the output holds every level asked for; 1: it holds the coarse levels (COPCFirstPoints)
          and the rest is being read; 2: the rest is read: RefineCOPC outputs it on the next update.
        </Documentation>
      </IntVectorProperty>
      <Property name="RefineCOPC" command="RefineCOPC" panel_visibility="never">
        <Documentation>
          Wait for the remaining COPC levels (COPCFirstPoints) and make the next update output them.
          pvpython: reader.SMProxy.InvokeCommand('RefineCOPC'), then reader.UpdatePipeline().
        </Documentation>
      </Property>
      <StringVectorProperty name="LastErrorMessage" command="GetLastErrorMessage" information_only="1" panel_visibility="never">
        <Documentation>Why the last read failed ("" after a success).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="las laz LAS LAZ" file_description="LiDAR LAS/LAZ files (PointGI)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="filters">
    <SourceProxy name="PointGIEstimateNormals" class="vtkPointGINormalEstimation" label="PointGI Estimate Normals">
      <Documentation
        short_help="Normals (PCL), per-point splat radius and albedo for raw point clouds such as LiDAR."
        long_help="One k-nearest-neighbour pass gives PCA normals (pcl::NormalEstimationOMP), oriented up or towards a viewpoint, and a splat radius from the local spacing; albedo from RGB, intensity or classification.">
        Outputs Normals (active), radius (splat radius = RadiusScale x local spacing, read by the
        Point Cloud GI representation's GIRadiusArray) and, with AlbedoFrom, albedo (linear float
        RGB, the representation's GIAlbedoArray). Orientation Up suits aerial scans; Viewpoint
        flips normals towards the scanner position.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" optional="1"/>
      </InputProperty>
      <IntVectorProperty name="ComputeNormals" command="SetComputeNormals" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Estimate normals (off: keep the input's normals, compute radius/albedo only).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfNeighbors" command="SetNumberOfNeighbors" number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="3" max="200"/>
        <Documentation>k of the k-nearest-neighbour search.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SearchRadius" command="SetSearchRadius" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>When above 0: all neighbours within this radius instead of k-NN (PCL backend).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Backend" command="SetBackend" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="PCL"/>
          <Entry value="1" text="VTK PCA"/>
        </EnumerationDomain>
        <Documentation>PCL's NormalEstimationOMP, or VTK's vtkPCANormalEstimation (used anyway when built without PCL).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Orientation" command="SetOrientation" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Up (+Z)"/>
          <Entry value="1" text="Viewpoint"/>
          <Entry value="2" text="None"/>
        </EnumerationDomain>
        <Documentation>Normal sign: towards +Z (aerial scans), towards ViewPoint (scanner position), or as PCA gives.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ViewPoint" command="SetViewPoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>Scanner position for the Viewpoint orientation (data coordinates).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ComputeRadius" command="SetComputeRadius" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Write the per-point splat radius array "radius".</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RadiusScale" command="SetRadiusScale" number_of_elements="1" default_values="1.3">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>radius = RadiusScale x local spacing (r_k sqrt(pi/k)).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AlbedoFrom" command="SetAlbedoFrom" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="RGB"/>
          <Entry value="2" text="Intensity"/>
          <Entry value="3" text="Classification"/>
        </EnumerationDomain>
        <Documentation>Source of the "albedo" array: RGB (sRGB to linear), Intensity (normalised by its 99th percentile), Classification (ASPRS colour table).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="RGBArrayName" command="SetRGBArrayName" number_of_elements="1" default_values="RGB" panel_visibility="advanced"/>
      <StringVectorProperty name="IntensityArrayName" command="SetIntensityArrayName" number_of_elements="1" default_values="Intensity" panel_visibility="advanced"/>
      <StringVectorProperty name="ClassificationArrayName" command="SetClassificationArrayName" number_of_elements="1" default_values="Classification" panel_visibility="advanced"/>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>Threads of the PCL backend (0: all).</Documentation>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
