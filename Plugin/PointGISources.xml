<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="PointGIScene" class="vtkPointGISceneSource" label="PointGI Scene">
      <Documentation
        short_help="A built-in PointGI point-cloud scene (Cornell box, sphere, plane)."
        long_help="Point clouds sampled with uniform density from scenes of known geometry.">
        Built-in scenes of the PointGI plugin, sampled with uniform density from a fixed seed.
        Each point has Normals and a linear float RGB array named albedo. Cornell: a closed
        2 x 2 x 3 m room with a red left wall, a green right wall, white elsewhere (albedo
        0.7) and two boxes. Sphere: a closed unit sphere with inward normals (albedo 0.5).
        Plane: a 4 x 4 m floor with an occluder square. Street: open ground and two
        buildings, the outdoor case for the sun and the sky. Cornell Glossy: the Cornell room with
        a glossy tall box (diffuse 0.3 plus a normalized Phong lobe, ks 0.5, shininess 30,
        as point arrays specular and shininess). Show it with the "Point Cloud GI"
        representation.
      </Documentation>
      <IntVectorProperty name="Scene" command="SetScene" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cornell"/>
          <Entry value="1" text="Sphere"/>
          <Entry value="2" text="Plane"/>
          <Entry value="3" text="Cornell Glossy"/>
          <Entry value="4" text="Street"/>
        </EnumerationDomain>
        <Documentation>Which scene to sample.</Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="NumberOfPoints" command="SetNumberOfPoints" number_of_elements="1" default_values="100000">
        <IntRangeDomain name="range" min="1" max="100000000"/>
        <Documentation>Approximate number of points (default 100000). Rendering time grows about linearly with it.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <Documentation>Seed of the sampling jitter; the same seed gives the same points.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Occluder" command="SetOccluder" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Plane scene only: add the occluder square that casts a shadow.</Documentation>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
