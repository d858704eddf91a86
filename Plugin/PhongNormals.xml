<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="PhongNormals" class="vtkOpenMeshNormals" label="Phong Normals (OpenMesh)">
      <Documentation
        short_help="Face and vertex normals computed on an OpenMesh halfedge mesh."
        long_help="Computes cell normals (Newell) and point normals (unweighted, area- or angle-weighted) on an OpenMesh halfedge mesh, with optional crease splitting.">
        Cell normals are unit Newell normals; point normals sum the unit face normals around
        each point with the chosen weight. With Splitting on, points are duplicated where
        neighbouring faces meet at more than the feature angle. Strips become triangles;
        vertices and lines pass through. Non-manifold faces are kept (with duplicated vertices)
        and counted in a warning. In parallel, point normals at piece boundaries equal the
        serial result: from the ghost level requested when it arrives, else by exchanging the
        boundary points' normal sums between the ranks.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Polygonal data (polygons and/or triangle strips).</Documentation>
      </InputProperty>
      <IntVectorProperty name="VertexNormalWeighting" command="SetVertexNormalWeighting"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Unweighted"/>
          <Entry value="1" text="Area"/>
          <Entry value="2" text="Angle"/>
        </EnumerationDomain>
        <Documentation>How face normals are weighted into a point normal: unweighted (OpenMesh's default), by face area (OpenMesh's "correct" normals) or by the corner angle. Default: Unweighted.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputePointNormals" command="SetComputePointNormals"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Compute point normals (builds the halfedge mesh). Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeCellNormals" command="SetComputeCellNormals"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Compute cell normals. Default: on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Splitting" command="SetSplitting" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Duplicate points along creases sharper than the feature angle, and along boundaries. Default: on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle" number_of_elements="1"
        default_values="30">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation>Angle (degrees) between neighbouring face normals above which an edge is a crease. Default: 30.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Splitting" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <PropertyGroup label="Normals">
        <Property name="VertexNormalWeighting"/>
        <Property name="ComputePointNormals"/>
        <Property name="ComputeCellNormals"/>
        <Property name="Splitting"/>
        <Property name="FeatureAngle"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Phong Shading"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
