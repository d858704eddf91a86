<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- A surface representation that shows PhongColor as computed (vtkPhongColorRepresentation:
         direct scalars from cells or points, wherever the array is, VTK's lighting off). -->
    <RepresentationProxy name="PhongColorRepresentation"
      class="vtkPhongColorRepresentation"
      processes="client|renderserver|dataserver"
      base_proxygroup="representations"
      base_proxyname="SurfaceRepresentation">
      <Documentation>
        Surface representation that shows the PhongColor array (Phong Intensity's output)
        unlit and without a lookup table: each pixel is the filter's colour.
      </Documentation>
    </RepresentationProxy>

    <!-- "Phong Colors" in the Representation list of every surface display; Phong Intensity
         asks for it by a RepresentationType hint, so Apply shows its colours. -->
    <Extension name="GeometryRepresentation">
      <RepresentationType subproxy="PhongColorRepresentation" text="Phong Colors" subtype="Surface"/>
      <SubProxy>
        <Proxy name="PhongColorRepresentation"
          proxygroup="representations" proxyname="PhongColorRepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
