<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- A surface representation that shows PhongColor as computed (vtkPhongColorRepresentation:
         direct scalars from cells or points, wherever the array is, VTK's lighting off). Its
         client-side proxy, vtkSMPhongColorRepresentationProxy (the element's name), makes the
         display say so: choosing "Phong Colors" colours the display by PhongColor with Map
         Scalars off, so the colour toolbar reads PhongColor, not "Solid Color". -->
    <PhongColorRepresentationProxy name="PhongColorRepresentation"
      class="vtkPhongColorRepresentation"
      processes="client|renderserver|dataserver"
      base_proxygroup="representations"
      base_proxyname="SurfaceRepresentation">
      <Documentation>
        Surface representation that shows the PhongColor array (Phong Intensity's output)
        unlit and without a lookup table: each pixel is the filter's colour.
      </Documentation>
    </PhongColorRepresentationProxy>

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
