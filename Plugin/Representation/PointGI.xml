<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!--
      The "Point Cloud GI" representation. Its base is SurfaceRepresentationBase
      (the proxy SurfaceRepresentation is built on) rather than
      SurfaceRepresentation itself: SurfaceRepresentation's class is
      vtkGeometryRepresentationWithFaces and adds Backface* properties whose
      commands a vtkGeometryRepresentation subclass does not have.
    -->
    <RepresentationProxy name="PointGIRepresentation"
                         class="vtkPointGIRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="internal_representations"
                         base_proxyname="SurfaceRepresentationBase">
      <Documentation
        short_help="Point cloud lit with global illumination (PointGI).">
        Shows the input's points as splats lit by a spot light with shadows
        (PointGI's render pass), composited with the rest of the scene.
        Points need a "Normals" point array (estimate normals first, e.g. with
        the Point Dataset Normals / PCA normal estimation filters); points
        without normals are lit as disks facing the viewer. Selection and
        picking work on the points as ParaView draws them.
      </Documentation>

      <InputProperty command="SetInputConnection" name="Input">
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <InputArrayDomain attribute_type="any" name="input_array_any"/>
        <InputArrayDomain attribute_type="cell" name="input_array_cell" optional="1"/>
        <InputArrayDomain attribute_type="point" name="input_array_point" optional="1"/>
        <InputArrayDomain attribute_type="cell" name="input_array_cell_1" number_of_components="1" optional="1"/>
        <InputArrayDomain attribute_type="point" name="input_array_point_1" number_of_components="1" optional="1"/>
        <InputArrayDomain attribute_type="point" name="input_array_point_2" number_of_components="2" optional="1"/>
        <InputArrayDomain attribute_type="cell" name="input_array_cell_3" number_of_components="3" optional="1"/>
        <InputArrayDomain attribute_type="point" name="input_array_point_3" number_of_components="3" optional="1"/>
        <Documentation>Set the input to the representation.</Documentation>
      </InputProperty>


      <!-- ===================== Light ===================== -->
      <IntVectorProperty name="GILightMode"
                         label="Light Mode"
                         command="SetGILightMode"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Explicit"/>
          <Entry value="1" text="Automatic"/>
          <Entry value="2" text="Follow view's first spot light"/>
          <Entry value="3" text="Sun and sky"/>
          <Entry value="4" text="Point lights"/>
          <Entry value="5" text="Follow view's lights"/>
          <Entry value="6" text="Automatic spot"/>
        </EnumerationDomain>
        <Documentation>
          Which light. Default Automatic: the light that fits the scene,
          chosen from the data and the camera of the first frame after the
          data change, then fixed in the world (orbiting keeps the shadows).
          Open scenes (terrain, cities, building exteriors, single objects)
          get the sun and the sky, the sun over the camera's shoulder at Sun
          Elevation; enclosed scenes (a room: a floor and a ceiling facing
          down over most of the ground plane) get a spot under the ceiling,
          with the camera inside or outside (then it sees the inside through
          the back-facing walls); a closed shell without normals seen from
          outside gets a spot at the camera, aimed at the focal point (Light
          Intensity: W/m^2 there). Automatic
          spot: a spot above the centre of the points' bounds (along Up
          Direction) at 1.5 times their diagonal, aimed at the centre, cutoff
          covering the bounds, or under the top of the bounds with the camera
          inside them; Light Intensity is then the irradiance in W/m^2 at the
          aim point. Explicit: Light Position, Light Focal
          Point, Light Cutoff/Beam Angle and Light Intensity (W/sr) as given.
          Follow view's first spot light: position, focal point, cone angle
          (as cutoff), colour and intensity of the view's first switched-on
          positional light with a cone angle below 90 degrees (add one with
          the Light Inspector, Type Positional); falls back to Automatic
          spot when there is none. Sun and sky: a directional light from Sun Azimuth
          and Sun Elevation (or Sun Direction, or Sun Date), with Sun
          Irradiance (DNI, W/m^2); its shadow map is an orthographic view
          fitted to the points, so an open scene (terrain, a city, a building
          from outside) is lit everywhere; and a sky dome of Sky Irradiance
          (DHI, W/m^2) that the scene occludes. Point lights: an isotropic
          point light at Point Light Position with Point Light Intensity
          (W/sr) and Point Light Color, shadowed by six shadow maps (a cube)
          and seeding VPLs over the whole sphere of directions. Follow view's
          lights: every switched-on light of the view (the Light Inspector's
          lights, the light kit, the headlight): a positional light with a cone
          below 90 degrees becomes a spot, a wider one a point light, a
          directional one a sun (intensity times Light Intensity in W/sr, or
          times Sun Irradiance in W/m^2 for directional lights; its diffuse
          colour); lights that move with the camera redo the light side on
          every camera move. Changing the light re-renders the light's
          shadow map (cost: one extra pass over the points).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="GILightPosition"
                            label="Light Position"
                            command="SetGILightPosition"
                            number_of_elements="3"
                            default_values="0 0 1">
        <Documentation>
          Explicit mode only: spot light position in world coordinates (scene
          units). Default (0, 0, 1).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="0"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GILightFocalPoint"
                            label="Light Focal Point"
                            command="SetGILightFocalPoint"
                            number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>
          Explicit mode only: the point the spot aims at, world coordinates.
          Default (0, 0, 0).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="0"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GILightCutoffAngle"
                            label="Light Cutoff Angle"
                            command="SetGILightCutoffAngle"
                            number_of_elements="1"
                            default_values="45">
        <DoubleRangeDomain name="range" min="0.1" max="89"/>
        <Documentation>
          Explicit mode only: spot cutoff half-angle in degrees, no light beyond
          it; [0.1, 89] (the shadow map is one perspective view). Default 45.
          Wider cones spread the shadow map's texels over more area (softer,
          blockier shadows at the same resolution).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="0"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GILightBeamAngle"
                            label="Light Beam Angle"
                            command="SetGILightBeamAngle"
                            number_of_elements="1"
                            default_values="35">
        <DoubleRangeDomain name="range" min="0" max="89"/>
        <Documentation>
          Spot beam half-angle in degrees: full intensity inside it, falling
          linearly in angle to zero at the cutoff (the profile of Mitsuba's
          spot emitter); clamped to the cutoff. Default 35. Used in Explicit
          and Follow modes (Automatic uses 0.8 x its cutoff). No cost.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="1" inverse="1"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GILightIntensity"
                            label="Light Intensity"
                            command="SetGILightIntensity"
                            number_of_elements="1"
                            default_values="3.14159265358979">
        <DoubleRangeDomain name="range" min="0" max="1e30"/>
        <Documentation>
          Light strength, finite and &gt;= 0. Explicit mode: radiant intensity
          in W/sr. Automatic mode: irradiance in W/m^2 at the aim point (the
          radiant intensity is this times the squared light distance), so a
          white Lambertian point facing the light shows radiance albedo x
          value / pi. Follow mode: a factor on the followed light's
          Intensity. Default pi (about 3.14159). No cost.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GILightColor"
                            label="Light Color"
                            command="SetGILightColor"
                            number_of_elements="3"
                            default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>
          Linear RGB colour multiplying the light intensity, each in [0, 1].
          Default white (1, 1, 1). Ignored in Follow mode (the followed
          light's diffuse colour is used).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="2" inverse="1"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GISunAzimuth"
                            label="Sun Azimuth"
                            command="SetGISunAzimuth"
                            number_of_elements="1"
                            default_values="135">
        <DoubleRangeDomain name="range" min="0" max="360"/>
        <Documentation>
          Sun mode: the sun's azimuth in degrees, clockwise from north seen
          from above (90 is east), as surveying and pvlib count it. North is +y
          projected on the ground plane (normal to Up Direction); -z when up is
          along y. Default 135 (south-east). Ignored when Sun Direction is set.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GISunElevation"
                            label="Sun Elevation"
                            command="SetGISunElevation"
                            number_of_elements="1"
                            default_values="45">
        <DoubleRangeDomain name="range" min="0" max="90"/>
        <Documentation>
          Sun mode: the sun's elevation in degrees above the ground plane
          (normal to Up Direction). Default 45. Low suns give long shadows and
          grazing light. Ignored when Sun Direction is set.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GISunAngularDiameter"
                            label="Sun Angular Diameter"
                            command="SetGISunAngularDiameter"
                            number_of_elements="1"
                            default_values="0.53">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>
          The sun's angular diameter in degrees, [0, 10]. Default 0.53, the
          real sun's: shadows are soft, the penumbra about this angle times
          the distance from the occluder wide. 0: hard shadows. Cost: a
          blocker search and a wider filter per shaded pixel in the sun's
          shadow test (a few ms per frame).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GISunDirection"
                            label="Sun Direction"
                            command="SetGISunDirection"
                            number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>
          Sun mode: the direction towards the sun in world coordinates (any
          length). Default (0, 0, 0): from Sun Azimuth and Sun Elevation.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GISunIrradiance"
                            label="Sun Irradiance"
                            command="SetGISunIrradiance"
                            number_of_elements="1"
                            default_values="3.14159265358979">
        <DoubleRangeDomain name="range" min="0" max="1e+30"/>
        <Documentation>
          Sun mode: the direct normal irradiance (DNI) in W/m^2 on a surface
          facing the sun; a white Lambertian surface facing it has radiance
          DNI / pi. Default pi (radiance 1 there). A clear day's DNI is about
          800-1000 W/m^2; lower the exposure to match. Negative values are
          refused. No cost.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GISunColor"
                            label="Sun Color"
                            command="SetGISunColor"
                            number_of_elements="3"
                            default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>
          Sun mode: linear RGB colour multiplying the sun's irradiance, each
          in [0, 1]. Default white (1, 1, 1).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </DoubleVectorProperty>

      <StringVectorProperty name="GISunDate"
                            label="Sun Date"
                            command="SetGISunDate"
                            number_of_elements="1"
                            default_values="">
        <Documentation>
          Sun mode: the sun's position at this local date and time with its
          UTC offset, YYYY-MM-DDTHH:MM[:SS]+HH:MM (for example
          2024-06-21T15:30+02:00, or Z for UTC), at Latitude and Longitude.
          Empty (the default): Sun Azimuth and Sun Elevation are used. The
          position comes from libnova (geometric elevation, no refraction);
          north is +y of the data. A sun below the horizon gives no sunlight,
          with a warning.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </StringVectorProperty>

      <DoubleVectorProperty name="GILatitude"
                            label="Latitude"
                            command="SetGILatitude"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="-90" max="90"/>
        <Documentation>
          Sun mode with a Sun Date: the data's latitude in degrees, north
          positive. Default 0.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GILongitude"
                            label="Longitude"
                            command="SetGILongitude"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="-180" max="180"/>
        <Documentation>
          Sun mode with a Sun Date: the data's longitude in degrees, east
          positive. Default 0.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="GILocationFromCRS"
                         label="Location From CRS"
                         command="SetGILocationFromCRS"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Sun mode with a Sun Date: take the latitude and longitude from the
          data's coordinate reference system where it has one (LAS/LAZ files
          opened with the PointGI LAS reader carry it), at the centre of the
          points, through PROJ; Latitude and Longitude are then used only
          for data without a CRS. Default on.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="GISkyIrradiance"
                            label="Sky Irradiance"
                            command="SetGISkyIrradiance"
                            number_of_elements="1"
                            default_values="0.8">
        <DoubleRangeDomain name="range" min="0" max="1e+30"/>
        <Documentation>
          Sun and sky mode: the sky's diffuse horizontal irradiance (DHI) in
          W/m^2, what an open horizontal surface receives from the sky; 0
          turns the sky off. Default 0.8. The scene occludes the sky: each
          point's share comes from its visibility along Sky Samples
          directions, computed once per change of the points or the sky
          (camera moves cost nothing). This is the ambient occlusion of
          airborne LiDAR, computed as light. Negative values are refused.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </DoubleVectorProperty>

      <IntVectorProperty name="GISkyModel"
                         label="Sky Model"
                         command="SetGISkyModel"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform"/>
          <Entry value="1" text="CIE-Overcast"/>
          <Entry value="2" text="CIE-Clear"/>
        </EnumerationDomain>
        <Documentation>
          Sun and sky mode: the sky's luminance distribution, normalised to
          the Sky Irradiance: Uniform; CIE-Overcast (CIE S 011 standard
          overcast sky, type 1: the zenith three times as bright as the
          horizon); CIE-Clear (the default, type 12: bright around the sun and
          towards the horizon). No cost.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="GISkySamples"
                         label="Sky Samples"
                         command="SetGISkySamples"
                         number_of_elements="1"
                         default_values="64">
        <IntRangeDomain name="range" min="8" max="1024"/>
        <Documentation>
          Sun and sky mode: sky directions whose visibility each point gets,
          [8, 1024]. Default 64. More give smoother sky shadows; the cost, paid
          once per change of the points or the sky, is one depth map and one
          pass over the points per direction.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="GISkyMapResolution"
                         label="Sky Map Resolution"
                         command="SetGISkyMapResolution"
                         number_of_elements="1"
                         default_values="256">
        <IntRangeDomain name="range" min="64" max="4096"/>
        <Documentation>
          Sun and sky mode: side in texels of each sky direction's depth map,
          [64, 4096]. Default 256. Finer maps resolve the occlusion of smaller
          features; the cost grows with its square.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="GISkyColor"
                            label="Sky Color"
                            command="SetGISkyColor"
                            number_of_elements="3"
                            default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>
          Sun and sky mode: linear RGB colour multiplying the sky's
          irradiance, each in [0, 1]. Default white (1, 1, 1).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="3"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GIPointLightPosition"
                            label="Point Light Position"
                            command="SetGIPointLightPosition"
                            number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>
          Point lights mode: the point light's position, world coordinates.
          Default (0, 0, 0).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="4"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GIPointLightIntensity"
                            label="Point Light Intensity"
                            command="SetGIPointLightIntensity"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1e+30"/>
        <Documentation>
          Point lights mode: radiant intensity in W/sr (a surface at distance
          d facing the light receives I / d^2 W/m^2). Default 1. Negative
          values are refused. Costs six shadow maps.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="4"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GIPointLightColor"
                            label="Point Light Color"
                            command="SetGIPointLightColor"
                            number_of_elements="3"
                            default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>
          Point lights mode: linear RGB colour multiplying the intensity,
          each in [0, 1]. Default white (1, 1, 1).
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GILightMode" value="4"/>
        </Hints>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GIUpDirection"
                            label="Up Direction"
                            command="SetGIUpDirection"
                            number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>
          The data's up direction in world coordinates, in which the sun's
          azimuth and elevation are measured and by which the automatic light
          is placed. Default (0, 0, 0): automatic, from the data: an
          "UpDirection" field-data array, +z for georeferenced data (LAS/LAZ),
          else the side most surfaces face (scanned surfaces face up, walls
          come in pairs), else the flat axis of a flat cloud, else +z.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="GIShadows"
                         label="Shadows"
                         command="SetGIShadows"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Shadows from the spot's shadow map. Default on. Off saves the
          shadow-map lookups in the lighting stage (the light G-buffer is still
          drawn for the light's view); points then receive light through
          occluders.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GIShadowMapResolution"
                         label="Shadow Map Resolution"
                         command="SetGIShadowMapResolution"
                         number_of_elements="1"
                         default_values="1024">
        <IntRangeDomain name="range" min="64" max="8192"/>
        <Documentation>
          Shadow-map (light G-buffer) size in texels per side, [64, 8192].
          Default 1024. Higher: sharper shadow edges and fewer light leaks
          between nearby surfaces; costs GPU memory (about 24 bytes per texel:
          1024 -> 24 MiB, 4096 -> 384 MiB) and fill time when the light or
          the points change.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GIPreset" value="0"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="GIShadowBias"
                            label="Shadow Bias"
                            command="SetGIShadowBias"
                            number_of_elements="1"
                            default_values="1.5"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          Shadow depth bias in shadow-map texels (slope-scaled), [0, 100].
          Default 1.5. Raise it if lit surfaces show speckled self-shadowing
          ("shadow acne"); lower it if shadows detach from their occluders.
          No cost.
        </Documentation>
      </DoubleVectorProperty>

      <!-- ===================== Indirect ===================== -->
      <IntVectorProperty name="GIAppliedSettings"
                         command="GetGIAppliedSettings"
                         information_only="1"
                         number_of_elements="6"
                         default_values="0 0 0 0 0 0"
                         panel_visibility="never">
        <SimpleIntInformationHelper/>
        <Documentation>
          Diagnostics: Bounces, VPLs, Interleave, ISM resolution, pull-push iterations and
          shadow-map resolution as the view's GI pass holds them (after GIPreset).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GIPassState"
                         command="GetGIPassState"
                         information_only="1"
                         number_of_elements="8"
                         default_values="0 0 0 0 0 0 0 0"
                         panel_visibility="never">
        <SimpleIntInformationHelper/>
        <Documentation>
          Diagnostics (tests): the view's GI pass after its last frame: inserted in the view,
          last frame ran GI, CacheCameraGBuffer, last frame reused the camera G-buffer,
          camera-gbuffer stage runs, light-gbuffer stage runs, GI points drawn, TwoSided.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="GIWriteHDR"
                            command="WriteGIHDR"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="never">
        <Documentation>
          Diagnostics (tests): setting a path prefix writes the last GI frame's linear HDR
          radiance and view depth on every render rank, as prefix.rankN.pfm and
          prefix.rankN.depth.pfm (portable float maps, before compositing).
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="GIWriteStats"
                            command="WriteGIStats"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="never">
        <Documentation>
          Benchmarks: setting a path prefix writes every render rank's view of the last GI
          frame (points, gather bytes and time, memory, stage times) as prefix.rankN.json.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="GICollectTimings"
                         command="SetGICollectTimings"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="never">
        <BooleanDomain name="bool"/>
        <Documentation>
          Benchmarks: measure each GI stage's GPU time (costs a query per stage).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GIDistributed"
                            command="GetGIDistributed"
                            information_only="1"
                            number_of_elements="6"
                            default_values="1 0 0 0 0 0"
                            panel_visibility="never">
        <SimpleDoubleInformationHelper/>
        <Documentation>
          Diagnostics (tests, benchmarks): distributed rendering as the GI pass on the
          first server rank sees it: render ranks sharing the light side (1: one process),
          this rank's own points (the camera G-buffer's), points in the whole cloud (every
          rank holds them for the light side), bytes this rank received in the last
          gather, seconds of the last build's collective steps, and the number of builds.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GILastLight"
                            command="GetGILastLight"
                            information_only="1"
                            number_of_elements="9"
                            default_values="0 0 0 0 0 0 0 0 0"
                            panel_visibility="never">
        <SimpleDoubleInformationHelper/>
        <Documentation>
          Diagnostics (tests): the spot light of the GI pass's last frame after the light mode:
          position, focal point, cutoff and beam angles (degrees), intensity (W/sr).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GILastFrame"
                            label="Last Frame"
                            command="GetGILastFrame"
                            information_only="1"
                            number_of_elements="6"
                            default_values="0 0 0 0 0 0"
                            panel_visibility="advanced">
        <SimpleDoubleInformationHelper/>
        <Documentation>
          What the GI pass chose in its last frame: the exposure applied, 1 when
          it was automatic (Exposure 0), the up direction (x, y, z), and the
          fraction of the ground plane the data roof over (at least 0.6:
          enclosed, a room).
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="GILastUpSource"
                            label="Up Direction From"
                            command="GetGILastUpSource"
                            information_only="1"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="advanced">
        <SimpleStringInformationHelper/>
        <Documentation>
          Where the last frame's up direction came from: setting (Up
          Direction), field (an UpDirection field-data array), crs
          (georeferenced data: +z), normals, shape, default (+z).
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="GILastAutomaticLight"
                            label="Automatic Light"
                            command="GetGILastAutomaticLight"
                            information_only="1"
                            number_of_elements="1"
                            default_values=""
                            panel_visibility="advanced">
        <SimpleStringInformationHelper/>
        <Documentation>
          The light the Automatic light mode chose in the last frame: sun and
          sky, spot under the ceiling, or spot at the camera (empty in the
          other modes).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="GIPreset"
                         label="Preset"
                         command="SetGIPreset"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Custom"/>
          <Entry value="1" text="Fast"/>
          <Entry value="2" text="Balanced"/>
          <Entry value="3" text="Quality"/>
        </EnumerationDomain>
        <Documentation>
          Quality preset picked from the measured time-against-error front (README, Presets;
          the table lives in vtkPointGIPreset). Custom (default): the individual settings below
          apply. Fast: 1 bounce, 64 VPLs, interleave 4, ISM 32, pull-push 2, shadow map 512.
          Balanced: 2 bounces, 256 VPLs, interleave 4, ISM 32, pull-push 2, shadow map 1024.
          Quality: 3 bounces, 1024 VPLs, interleave 4, ISM 64, pull-push 2, shadow map 1024.
          While a preset other than Custom is chosen, its values replace Bounces, VPLs,
          Interleave, ISM Resolution, Pull-Push Iterations and Shadow Map Resolution (those
          properties are hidden and keep their own values for when Custom is chosen again);
          all other settings stay as set.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GIBounces"
                         label="Bounces"
                         command="SetGIBounces"
                         number_of_elements="1"
                         default_values="3">
        <IntRangeDomain name="range" min="0" max="8"/>
        <Documentation>Indirect bounces, 0-8: 0 is direct light only; K adds light reflected up to K times, through K sets of virtual point lights. Default 3 (the 4th bounce adds about 3% to the Cornell box's image). Each bounce adds an imperfect-shadow-map and a redistribution stage (see the README's bounce table for the cost).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GIPreset" value="0"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="GIBounceThreshold"
                         label="Bounce Threshold"
                         command="SetGIBounceThreshold"
                         number_of_elements="1"
                         default_values="0.01"
                         panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Adaptive bounces: stop when the next bounce would carry less than this fraction of the first bounce's flux, 0-1. Default 0.01; 0 always runs all Bounces. Saves the stages of bounces that would add nothing visible.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="GIPreviousVPLOnly"
                         label="Previous VPL Only"
                         command="SetGIPreviousVPLOnly"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>On (default): VPLs pass on only the light of their previous VPL (Knecht's chain; every bounce shades the image, one shading pass per bounce; within about 2% per bounce on the sphere furnace). Off: they pass on that plus the spot's direct light (the paper's figure 3; two shading passes whatever the bounce count, cheaper from 3 bounces on, noisier per bounce). Both converge to the same image.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GICacheIndirectLight"
                         label="Cache Indirect Light"
                         command="SetGICacheIndirectLight"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>On (default): on a diffuse scene each point keeps its filtered indirect light while only the camera moves, so orbiting shades only the pixels of points not seen before (Cornell, 1M points: indirect shading 56 instead of 173 ms per camera-only frame); every pixel of a splat shows its point's light, the same view gives the same image, and the error against a path-traced reference is unchanged. Off: every pixel's indirect light is filtered per pixel every frame. Scenes with specular points never use it.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GICacheCameraGBuffer"
                         label="Cache Camera G-Buffer"
                         command="SetGICacheCameraGBuffer"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>On (default): the camera G-buffer is kept across frames and redrawn only when the camera, the view size, the points or their arrays, or the splat settings change, so moving or dimming the light with the camera standing skips it (Cornell, 1M points: 370-400 ms less per light-change frame); a render in which nothing the shading reads changed (exposure, tone mapping, other representations, a screenshot of the same view) only re-composes the kept image. The image is the same either way. Off: every frame redraws and re-shades.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GIVPLs"
                         label="VPLs"
                         command="SetGIVPLs"
                         number_of_elements="1"
                         default_values="256">
        <IntRangeDomain name="range" min="1" max="1024"/>
        <Documentation>Number of virtual point lights, 1-1024. Default 256. More VPLs: smoother indirect light and shadows; indirect shading cost grows linearly (divided by Interleave squared), the shadow-map stage cost does not.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GIPreset" value="0"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="GIISMResolution"
                         label="ISM Resolution"
                         command="SetGIISMResolution"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="512"/>
        <Documentation>Side of each VPL's imperfect shadow map in texels (a power of two), 0 or 8-512. Default 0, automatic: the VPLs share an atlas of ISM Atlas Resolution squared texels (64 at 256 VPLs, 128 at 64, 32 at 1024 with the default atlas), so the ISM stage costs about the same for any VPL count. A fixed value: sharper indirect shadows at higher values, the atlas ceil(sqrt(VPLs)) tiles wide (at most 8192 texels).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GIPreset" value="0"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="GIISMAtlasResolution"
                         label="ISM Atlas Resolution"
                         command="SetGIISMAtlasResolution"
                         number_of_elements="1"
                         default_values="1024"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="64" max="8192"/>
        <Documentation>Side in texels of the ISM atlas the automatic ISM Resolution shares among the VPLs, 64-8192. Default 1024 (4 MiB). Larger: sharper indirect shadows, ISM stage cost grows with its area. Ignored when ISM Resolution is not 0.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GIInterleave"
                         label="Interleave"
                         command="SetGIInterleave"
                         number_of_elements="1"
                         default_values="4">
        <EnumerationDomain name="enum"><Entry value="1" text="1"/><Entry value="2" text="2"/><Entry value="4" text="4"/><Entry value="8" text="8"/></EnumerationDomain>
        <Documentation>Interleaved sampling: S x S sub-images, each shaded by 1/S^2 of the VPLs (1, 2, 4 or 8). Default 4: indirect shading costs 1/16 of S = 1; the geometry-aware filter merges the sub-images.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GIPreset" value="0"/>
        </Hints>
      </IntVectorProperty>

      <IntVectorProperty name="GIPullPush"
                         label="Pull-Push Iterations"
                         command="SetGIPullPush"
                         number_of_elements="1"
                         default_values="2"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="8"/>
        <Documentation>Pull-push iterations filling holes in the imperfect shadow maps, 0-8. Default 2 (the paper: 2-3 suffice). Cheap.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="GIPreset" value="0"/>
        </Hints>
      </IntVectorProperty>

      <DoubleVectorProperty name="GIISMBias"
                         label="ISM Bias"
                         command="SetGIISMBias"
                         number_of_elements="1"
                         default_values="0.03"
                         panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Imperfect-shadow-map depth bias, relative to the distance to the VPL (a slope-scaled part is added automatically). Default 0.03. Higher: less false indirect shadowing, thinner indirect shadows.</Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="GIGeometryClamp"
                         label="Geometry Clamp"
                         command="SetGIGeometryClamp"
                         number_of_elements="1"
                         default_values="8"
                         panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Geometry-term clamp: the VPL-receiver distance in 1/d^2 is at least this many mean point spacings (0 = none). Default 8 (measured on the Cornell box against the path-traced reference: lower error than 3, and no blotches from later-bounce VPLs in corners). Removes fireflies from VPLs next to receivers at the price of a little energy in corners.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="GIFilter"
                         label="Geometry-Aware Filter"
                         command="SetGIFilter"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Geometry-aware filter merging the interleaved sub-images (respects depth and normal edges). Default on; off shows the interleave pattern.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GIDirect"
                         label="Direct Light"
                         command="SetGIDirect"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Direct light in the image; off shows the indirect light alone. Default on.</Documentation>
      </IntVectorProperty>

      <!-- ===================== Image ===================== -->
      <DoubleVectorProperty name="GIExposure"
                            label="Exposure"
                            command="SetGIExposure"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1e6"/>
        <Documentation>
          Linear factor applied to the radiance before tone mapping
          (dimensionless; 2 = one photographic stop brighter), [0, 1e6].
          Default 0: automatic, every frame the log-average luminance of the
          lit pixels (the background and the brightest 2% left out) maps to
          middle grey; any value above 0 turns it off. Cost: one pass over
          the image and a 1 KiB read-back. Does not change the linear HDR
          image.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="GIToneMapping"
                         label="Tone Mapping"
                         command="SetGIToneMapping"
                         number_of_elements="1"
                         default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clamp"/>
          <Entry value="1" text="Reinhard"/>
          <Entry value="2" text="Exponential"/>
          <Entry value="3" text="ACES"/>
        </EnumerationDomain>
        <Documentation>
          Operator mapping exposed radiance to display values, followed by sRGB
          encoding. Clamp: values above 1 saturate (physically faithful below
          1). Reinhard: x/(1+x), never saturates, flattens highlights.
          Exponential: 1-exp(-x). ACES: filmic curve with good contrast
          (default). All cost the same (one full-screen pass that runs
          anyway). When the view's own tone mapping is on (View > Tone
          Mapping), this setting is ignored and the GI image is handed to the
          view's tone mapping as linear radiance, so it is tone-mapped once.
        </Documentation>
      </IntVectorProperty>

      <!-- ===================== Material ===================== -->
      <StringVectorProperty name="GIAlbedoArray"
                            label="Albedo Array"
                            command="SetGIAlbedoArray"
                            number_of_elements="1"
                            default_values="Automatic"
                            no_custom_default="1">
        <ArrayListDomain name="array_list"
                         input_domain_name="input_array_point_3"
                         none_string="Automatic">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Point array with 3 components giving each point's diffuse albedo:
          float arrays as linear RGB in [0, 1] (the fraction of light
          reflected; values are clamped), unsigned char arrays as sRGB.
          "Automatic" (default): an array named "albedo" where there is one;
          else what ParaView shows: with Coloring by an array, its colours
          through the colour map (opacity ignored, read as sRGB, so the scalar
          bar tells the truth; an unsigned char RGB(A) array coloured by is
          used as the data's own sRGB colours); else an unsigned char RGB(A) array (LAS/LAZ
          RGB, PLY red/green/blue: "RGB", "RGBA", "Colors", ...); else the
          Solid Color. No cost beyond a re-upload of the points when changed.
        </Documentation>
      </StringVectorProperty>

      <DoubleVectorProperty name="GISplatScale"
                            label="Splat Scale"
                            command="SetGISplatScale"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>
          Factor on every point's splat radius, (0, 100]. Default 1 (radius
          from the local point spacing, or from the radius array). Larger
          splats close holes between sparse points but blur detail and cost
          fill time (roughly the square of the factor).
        </Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="GIRadiusArray"
                            label="Radius Array"
                            command="SetGIRadiusArray"
                            number_of_elements="1"
                            default_values="None"
                            no_custom_default="1">
        <ArrayListDomain name="array_list"
                         input_domain_name="input_array_point_1"
                         none_string="None">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Point array with 1 component giving each point's splat radius in
          scene units (e.g. from a scanner's footprint). "None" (default): radii
          from the local point spacing. Changing it re-uploads the points.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="GIProgressiveFrames"
                         label="Progressive Frames"
                         command="SetGIProgressiveFrames"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="1" max="1024"/>
        <Documentation>
          Progressive still frames. 1 (default): each render is one frame.
          Above 1: while nothing changes, each still render adds a frame with
          new virtual point lights, interleave pattern, sub-pixel offset and
          sky directions to
          a running mean that the view shows, up to this many frames; ParaView
          renders again by itself after you stop interacting until the mean is
          complete. The picture converges (Cornell scene against a path-traced
          reference: 16 frames have 0.34 x the error of one) and edges are
          anti-aliased. Each frame costs about one full GI frame; moving the
          camera or changing any setting restarts the mean. One setting per
          view: the most recently shown GI representation's applies.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GIRefinePoints"
                         label="Refine Points"
                         command="SetGIRefinePoints"
                         number_of_elements="1"
                         default_values="500000"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000000000"/>
        <Documentation>
          Clouds of more points than this get a first picture in seconds and
          are refined while nothing changes: the sky's per-point visibility
          in batches of directions over still renders (8 up to 1.5M points,
          more, with a smaller first one, above), the edge clip planes computed in the
          background (the view renders again by itself until the picture is
          refined). 0: everything in the first render, which then takes
          longer. Default 500,000. pvbatch always uses 0 (no client renders
          again). One setting per view.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GIInteractivePointBudget"
                         label="Interactive Point Budget"
                         command="SetGIInteractivePointBudget"
                         number_of_elements="1"
                         default_values="1000000"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000000000"/>
        <Documentation>
          While you drag the camera (interactive renders), the camera image is
          drawn from a stratified subset of at most this many points, with
          larger splats, so large clouds stay responsive; the still render
          that follows draws every point. 0: every point always. Default
          1,000,000. One setting per view.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GIAccumulation"
                         command="GetGIAccumulation"
                         information_only="1"
                         number_of_elements="3"
                         default_values="0 0 0"
                         panel_visibility="never">
        <SimpleIntInformationHelper/>
        <Documentation>
          The view's progressive refinement: the number of frames in the mean
          it shows, and 1 while another still render would refine the picture
          (a progressive frame; a large cloud's next sky batch), 2 while that
          waits for background work (a large cloud's edge clip planes: render
          a little later), 0 when it is complete (a script renders again while
          it is not 0), and the point count above which a cloud is refined
          after its first picture (0 in pvbatch, which has no client to render
          again: everything comes in the first frame).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="GIClipSplatsAtEdges"
                         label="Clip Splats At Edges"
                         command="SetGIClipSplatsAtEdges"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          On (default): each point's splat is cut by the planes of up to two
          other surfaces that meet its own at a sharp edge (box edges and
          corners), found once per data change from the neighbours' normals
          and positions (2 cores: about 0.13 s for 100,000 points, 1.2 s for
          a million). Silhouettes stay
          straight and lit edges throw no dark scallops onto the faces below
          them (Cornell scene against a path-traced reference, 100,000 points,
          2 bounces: relMSE 0.006 instead of 0.195). At open boundaries (a
          sheet's rim, the border of a scan) the outermost splats are cut about
          half a point spacing past their points. Smooth surfaces, points
          without normals and noisy normals keep whole disks. 16 bytes per
          point. Off: whole disks everywhere. One setting per view: the most
          recently shown GI representation's applies.
        </Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="GeometryRepresentation">
      <Documentation>
        Adds the "Point Cloud GI" representation type (PointGI plugin).
      </Documentation>
      <RepresentationType subproxy="PointGIRepresentation" text="Point Cloud GI"/>
      <SubProxy>
        <Proxy name="PointGIRepresentation"
               proxygroup="representations"
               proxyname="PointGIRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Point Cloud GI Light">
            <Property name="GILightMode"/>
            <Property name="GILightPosition"/>
            <Property name="GILightFocalPoint"/>
            <Property name="GILightCutoffAngle"/>
            <Property name="GILightBeamAngle"/>
            <Property name="GILightIntensity"/>
            <Property name="GILightColor"/>
            <Property name="GISunAzimuth"/>
            <Property name="GISunElevation"/>
            <Property name="GISunAngularDiameter"/>
            <Property name="GISunDirection"/>
            <Property name="GISunIrradiance"/>
            <Property name="GISunColor"/>
            <Property name="GISunDate"/>
            <Property name="GILatitude"/>
            <Property name="GILongitude"/>
            <Property name="GILocationFromCRS"/>
            <Property name="GISkyIrradiance"/>
            <Property name="GISkyModel"/>
            <Property name="GISkySamples"/>
            <Property name="GISkyMapResolution"/>
            <Property name="GISkyColor"/>
            <Property name="GIPointLightPosition"/>
            <Property name="GIPointLightIntensity"/>
            <Property name="GIPointLightColor"/>
            <Property name="GIUpDirection"/>
            <Property name="GIShadows"/>
            <Property name="GIShadowMapResolution"/>
            <Property name="GIShadowBias"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Point Cloud GI"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Point Cloud GI Indirect">
            <Property name="GIPreset"/>
            <Property name="GIAppliedSettings"/>
            <Property name="GIPassState"/>
            <Property name="GIDistributed"/>
            <Property name="GIAccumulation"/>
            <Property name="GIWriteHDR"/>
            <Property name="GIWriteStats"/>
            <Property name="GICollectTimings"/>
            <Property name="GILastLight"/>
            <Property name="GIBounces"/>
            <Property name="GIBounceThreshold"/>
            <Property name="GIPreviousVPLOnly"/>
            <Property name="GICacheIndirectLight"/>
            <Property name="GICacheCameraGBuffer"/>
            <Property name="GIVPLs"/>
            <Property name="GIISMResolution"/>
            <Property name="GIISMAtlasResolution"/>
            <Property name="GIInterleave"/>
            <Property name="GIPullPush"/>
            <Property name="GIISMBias"/>
            <Property name="GIGeometryClamp"/>
            <Property name="GIFilter"/>
            <Property name="GIDirect"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Point Cloud GI"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Point Cloud GI Image">
            <Property name="GIExposure"/>
            <Property name="GIToneMapping"/>
            <Property name="GIProgressiveFrames"/>
            <Property name="GIInteractivePointBudget"/>
            <Property name="GIRefinePoints"/>
            <Property name="GILastFrame"/>
            <Property name="GILastUpSource"/>
            <Property name="GILastAutomaticLight"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Point Cloud GI"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Point Cloud GI Material">
            <Property name="GIAlbedoArray"/>
            <Property name="GISplatScale"/>
            <Property name="GIRadiusArray"/>
            <Property name="GIClipSplatsAtEdges"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Point Cloud GI"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="UnstructuredGridRepresentation">
      <Documentation>
        Adds the "Point Cloud GI" representation type (PointGI plugin) for unstructured grids (the outputs of Clip, Threshold, Extract Selection, RedistributeDataSet, D3; multiblock and partitioned datasets): every point is drawn.
      </Documentation>
      <RepresentationType subproxy="PointGIRepresentation" text="Point Cloud GI"/>
      <SubProxy>
        <Proxy name="PointGIRepresentation"
               proxygroup="representations"
               proxyname="PointGIRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Point Cloud GI Light">
            <Property name="GILightMode"/>
            <Property name="GILightPosition"/>
            <Property name="GILightFocalPoint"/>
            <Property name="GILightCutoffAngle"/>
            <Property name="GILightBeamAngle"/>
            <Property name="GILightIntensity"/>
            <Property name="GILightColor"/>
            <Property name="GISunAzimuth"/>
            <Property name="GISunElevation"/>
            <Property name="GISunAngularDiameter"/>
            <Property name="GISunDirection"/>
            <Property name="GISunIrradiance"/>
            <Property name="GISunColor"/>
            <Property name="GISunDate"/>
            <Property name="GILatitude"/>
            <Property name="GILongitude"/>
            <Property name="GILocationFromCRS"/>
            <Property name="GISkyIrradiance"/>
            <Property name="GISkyModel"/>
            <Property name="GISkySamples"/>
            <Property name="GISkyMapResolution"/>
            <Property name="GISkyColor"/>
            <Property name="GIPointLightPosition"/>
            <Property name="GIPointLightIntensity"/>
            <Property name="GIPointLightColor"/>
            <Property name="GIUpDirection"/>
            <Property name="GIShadows"/>
            <Property name="GIShadowMapResolution"/>
            <Property name="GIShadowBias"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Point Cloud GI"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Point Cloud GI Indirect">
            <Property name="GIPreset"/>
            <Property name="GIAppliedSettings"/>
            <Property name="GIPassState"/>
            <Property name="GIDistributed"/>
            <Property name="GIAccumulation"/>
            <Property name="GIWriteHDR"/>
            <Property name="GIWriteStats"/>
            <Property name="GICollectTimings"/>
            <Property name="GILastLight"/>
            <Property name="GIBounces"/>
            <Property name="GIBounceThreshold"/>
            <Property name="GIPreviousVPLOnly"/>
            <Property name="GICacheIndirectLight"/>
            <Property name="GICacheCameraGBuffer"/>
            <Property name="GIVPLs"/>
            <Property name="GIISMResolution"/>
            <Property name="GIISMAtlasResolution"/>
            <Property name="GIInterleave"/>
            <Property name="GIPullPush"/>
            <Property name="GIISMBias"/>
            <Property name="GIGeometryClamp"/>
            <Property name="GIFilter"/>
            <Property name="GIDirect"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Point Cloud GI"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Point Cloud GI Image">
            <Property name="GIExposure"/>
            <Property name="GIToneMapping"/>
            <Property name="GIProgressiveFrames"/>
            <Property name="GIInteractivePointBudget"/>
            <Property name="GIRefinePoints"/>
            <Property name="GILastFrame"/>
            <Property name="GILastUpSource"/>
            <Property name="GILastAutomaticLight"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Point Cloud GI"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Point Cloud GI Material">
            <Property name="GIAlbedoArray"/>
            <Property name="GISplatScale"/>
            <Property name="GIRadiusArray"/>
            <Property name="GIClipSplatsAtEdges"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Point Cloud GI"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="StructuredGridRepresentation">
      <Documentation>
        Adds the "Point Cloud GI" representation type (PointGI plugin) for structured grids (the outputs of Clip, Threshold, Extract Selection, RedistributeDataSet, D3; multiblock and partitioned datasets): every point is drawn.
      </Documentation>
      <RepresentationType subproxy="PointGIRepresentation" text="Point Cloud GI"/>
      <SubProxy>
        <Proxy name="PointGIRepresentation"
               proxygroup="representations"
               proxyname="PointGIRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Point Cloud GI Light">
            <Property name="GILightMode"/>
            <Property name="GILightPosition"/>
            <Property name="GILightFocalPoint"/>
            <Property name="GILightCutoffAngle"/>
            <Property name="GILightBeamAngle"/>
            <Property name="GILightIntensity"/>
            <Property name="GILightColor"/>
            <Property name="GISunAzimuth"/>
            <Property name="GISunElevation"/>
            <Property name="GISunAngularDiameter"/>
            <Property name="GISunDirection"/>
            <Property name="GISunIrradiance"/>
            <Property name="GISunColor"/>
            <Property name="GISunDate"/>
            <Property name="GILatitude"/>
            <Property name="GILongitude"/>
            <Property name="GILocationFromCRS"/>
            <Property name="GISkyIrradiance"/>
            <Property name="GISkyModel"/>
            <Property name="GISkySamples"/>
            <Property name="GISkyMapResolution"/>
            <Property name="GISkyColor"/>
            <Property name="GIPointLightPosition"/>
            <Property name="GIPointLightIntensity"/>
            <Property name="GIPointLightColor"/>
            <Property name="GIUpDirection"/>
            <Property name="GIShadows"/>
            <Property name="GIShadowMapResolution"/>
            <Property name="GIShadowBias"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Point Cloud GI"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Point Cloud GI Indirect">
            <Property name="GIPreset"/>
            <Property name="GIAppliedSettings"/>
            <Property name="GIPassState"/>
            <Property name="GIDistributed"/>
            <Property name="GIAccumulation"/>
            <Property name="GIWriteHDR"/>
            <Property name="GIWriteStats"/>
            <Property name="GICollectTimings"/>
            <Property name="GILastLight"/>
            <Property name="GIBounces"/>
            <Property name="GIBounceThreshold"/>
            <Property name="GIPreviousVPLOnly"/>
            <Property name="GICacheIndirectLight"/>
            <Property name="GICacheCameraGBuffer"/>
            <Property name="GIVPLs"/>
            <Property name="GIISMResolution"/>
            <Property name="GIISMAtlasResolution"/>
            <Property name="GIInterleave"/>
            <Property name="GIPullPush"/>
            <Property name="GIISMBias"/>
            <Property name="GIGeometryClamp"/>
            <Property name="GIFilter"/>
            <Property name="GIDirect"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Point Cloud GI"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Point Cloud GI Image">
            <Property name="GIExposure"/>
            <Property name="GIToneMapping"/>
            <Property name="GIProgressiveFrames"/>
            <Property name="GIInteractivePointBudget"/>
            <Property name="GIRefinePoints"/>
            <Property name="GILastFrame"/>
            <Property name="GILastUpSource"/>
            <Property name="GILastAutomaticLight"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Point Cloud GI"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Point Cloud GI Material">
            <Property name="GIAlbedoArray"/>
            <Property name="GISplatScale"/>
            <Property name="GIRadiusArray"/>
            <Property name="GIClipSplatsAtEdges"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation" value="Point Cloud GI"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
