<ServerManagerConfiguration>
  <!-- Proxies only: the algorithms live in Filters/Core, the VTK adapters in Filters/VTK. -->
  <ProxyGroup name="implicit_functions">
    <Proxy name="HermiteRBF" class="vtkHermiteRBFFunction" label="Freeform">
      <Documentation short_help="Freeform dual sheet through Hermite constraints.">
        Hermite thin-plate RBF implicit surface [MGV11] (paper section 4.1): the sheet passes through
        every constraint position with the constraint's gradient as its normal. Positive along the gradients.
      </Documentation>
      <InputProperty name="Input" is_internal="1" />
      <DoubleVectorProperty name="Constraints" command="AddConstraint" clean_command="RemoveAllConstraints"
                            repeat_command="1" number_of_elements_per_command="6" number_of_elements="0"
                            default_values="none" use_index="0">
        <Documentation>Constraints as x y z gx gy gz, one after the other. The Freeform tool places them:
          Shift+click on the boundary.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Freeform Tool" panel_widget="dsm_freeform_tool">
        <Property name="Constraints" function="Constraints" />
        <Property name="Input" function="Input" />
      </PropertyGroup>
      <Hints>
        <ProxyList><Link name="Input" with_property="Input" /></ProxyList>
      </Hints>
    </Proxy>
    <Proxy name="SketchRBF" class="vtkSketchRBFFunction" label="2D Sketch">
      <Documentation short_help="2D sketch on a canvas plane, extruded along its normal.">
        A 2D Hermite RBF on a canvas plane (paper section 4.1, Fig. 7), extruded along the canvas normal.
        Canvas axes: U = Up x Normal, V = Up. Positive along the constraints' gradients.
      </Documentation>
      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3" default_values="0 0 0">
        <Documentation>A point of the canvas plane: canvas coordinates (0, 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Normal" command="SetNormal" number_of_elements="3" default_values="0 0 1">
        <Documentation>Canvas normal: the direction of extrusion.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Up" command="SetUp" number_of_elements="3" default_values="0 1 0">
        <Documentation>The canvas V axis (made orthogonal to the normal).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Constraints" command="AddConstraint" clean_command="RemoveAllConstraints"
                            repeat_command="1" number_of_elements_per_command="4" number_of_elements="4"
                            default_values="0 0 1 0" use_index="0">
        <Documentation>Constraints as u v gu gv in canvas coordinates. The 2D Sketch tool makes them from a
          stroke: Shift+drag in the view.</Documentation>
      </DoubleVectorProperty>
      <InputProperty name="Input" is_internal="1" />
      <PropertyGroup label="2D Sketch Tool" panel_widget="dsm_stroke_tool">
        <Property name="Origin" function="Origin" />
        <Property name="Normal" function="Normal" />
        <Property name="Up" function="Up" />
        <Property name="Constraints" function="Constraints" />
        <Property name="Input" function="Input" />
        <Hints><StrokeTool widget="SketchStrokeWidgetRepresentation" /></Hints>
      </PropertyGroup>
      <Hints>
        <ProxyList><Link name="Input" with_property="Input" /></ProxyList>
      </Hints>
    </Proxy>
    <Proxy name="StrokeCylinder" class="vtkCylinder" label="Cylinder (Stroke)">
      <Documentation short_help="Cylinder sheet drawn as a stroke.">
        A cylinder sheet made with the Cylinder tool (paper section 4.1, Fig. 7): a stroke drawn on the screen is
        projected onto a canvas parallel to the screen; its best-fit circle gives the center and the radius, the
        view direction the axis. Positive away from the axis.
      </Documentation>
      <InputProperty name="Input" is_internal="1" />
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3" default_values="0 0 0">
        <Documentation>A point on the axis.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Axis" command="SetAxis" number_of_elements="3" default_values="0 0 1">
        <Documentation>The axis direction.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>The radius.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Cylinder Tool" panel_widget="dsm_stroke_tool">
        <Property name="Center" function="Center" />
        <Property name="Axis" function="Axis" />
        <Property name="Radius" function="Radius" />
        <Property name="Input" function="Input" />
        <Hints><StrokeTool widget="CylinderStrokeWidgetRepresentation" /></Hints>
      </PropertyGroup>
      <Hints>
        <ProxyList><Link name="Input" with_property="Input" /></ProxyList>
      </Hints>
    </Proxy>
  </ProxyGroup>

  <!-- The sheet-editing tools' 3D widgets (Widgets/): a widget and its representation each. -->
  <ProxyGroup name="dual_sheet_widgets">
    <Proxy name="FreeformSheetRepresentation" class="vtkFreeformSheetRepresentation">
      <IntVectorProperty name="Visibility" command="SetVisibility" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <DoubleVectorProperty name="PlaceWidget" command="PlaceWidget" argument_is_array="1"
                            number_of_elements="6" default_values="none" />
      <DoubleVectorProperty name="Constraints" command="SetConstraint" set_number_command="SetNumberOfConstraints"
                            repeat_command="1" use_index="1" number_of_elements_per_command="6"
                            number_of_elements="0" default_values="none" information_property="ConstraintsInfo" />
      <DoubleVectorProperty name="ConstraintsInfo" command="GetConstraints" information_only="1">
        <DoubleArrayInformationHelper />
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="FreeformSheetWidget" class="vtkFreeformSheetWidget">
      <ProxyProperty name="Representation" command="SetRepresentation" />
      <IntVectorProperty name="Enabled" command="SetEnabled" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
    </Proxy>
    <Proxy name="CylinderStrokeRepresentation" class="vtkSheetStrokeRepresentation">
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0" />
      <IntVectorProperty name="Visibility" command="SetVisibility" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <DoubleVectorProperty name="PlaceWidget" command="PlaceWidget" argument_is_array="1"
                            number_of_elements="6" default_values="none" />
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3" default_values="0 0 0"
                            information_property="CenterInfo" />
      <DoubleVectorProperty name="CenterInfo" command="GetCenter" number_of_elements="3" default_values="0 0 0" information_only="1">
        <SimpleDoubleInformationHelper />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Axis" command="SetAxis" number_of_elements="3" default_values="0 0 0"
                            information_property="AxisInfo" />
      <DoubleVectorProperty name="AxisInfo" command="GetAxis" number_of_elements="3" default_values="0 0 0" information_only="1">
        <SimpleDoubleInformationHelper />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="0"
                            information_property="RadiusInfo" />
      <DoubleVectorProperty name="RadiusInfo" command="GetRadius" number_of_elements="1" default_values="0" information_only="1">
        <SimpleDoubleInformationHelper />
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="SketchStrokeRepresentation" class="vtkSheetStrokeRepresentation">
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="1" />
      <IntVectorProperty name="Visibility" command="SetVisibility" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <DoubleVectorProperty name="PlaceWidget" command="PlaceWidget" argument_is_array="1"
                            number_of_elements="6" default_values="none" />
      <DoubleVectorProperty name="Origin" command="SetOrigin" number_of_elements="3" default_values="0 0 0"
                            information_property="OriginInfo" />
      <DoubleVectorProperty name="OriginInfo" command="GetOrigin" number_of_elements="3" default_values="0 0 0" information_only="1">
        <SimpleDoubleInformationHelper />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Normal" command="SetNormal" number_of_elements="3" default_values="0 0 0"
                            information_property="NormalInfo" />
      <DoubleVectorProperty name="NormalInfo" command="GetNormal" number_of_elements="3" default_values="0 0 0" information_only="1">
        <SimpleDoubleInformationHelper />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Up" command="SetUp" number_of_elements="3" default_values="0 0 0"
                            information_property="UpInfo" />
      <DoubleVectorProperty name="UpInfo" command="GetUp" number_of_elements="3" default_values="0 0 0" information_only="1">
        <SimpleDoubleInformationHelper />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Constraints" command="SetConstraint" set_number_command="SetNumberOfConstraints"
                            repeat_command="1" use_index="1" number_of_elements_per_command="4"
                            number_of_elements="0" default_values="none" information_property="ConstraintsInfo" />
      <DoubleVectorProperty name="ConstraintsInfo" command="GetConstraints" information_only="1">
        <DoubleArrayInformationHelper />
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="FeatureGraphEditRepresentation" class="vtkFeatureGraphEditRepresentation">
      <IntVectorProperty name="Visibility" command="SetVisibility" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
    </Proxy>
    <Proxy name="FeatureGraphEditWidget" class="vtkFeatureGraphEditWidget">
      <ProxyProperty name="Representation" command="SetRepresentation" />
      <IntVectorProperty name="Enabled" command="SetEnabled" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
    </Proxy>
    <Proxy name="SheetStrokeWidget" class="vtkSheetStrokeWidget">
      <ProxyProperty name="Representation" command="SetRepresentation" />
      <IntVectorProperty name="Enabled" command="SetEnabled" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="representations">
    <NewWidgetRepresentationProxy name="FreeformSheetWidgetRepresentation" class="vtk3DWidgetRepresentation">
      <IntVectorProperty name="Enabled" command="SetEnabled" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <SubProxy>
        <Proxy name="Prop" proxygroup="dual_sheet_widgets" proxyname="FreeformSheetRepresentation" />
        <ExposedProperties>
          <Property name="Visibility" />
          <Property name="PlaceWidget" />
          <Property name="Constraints" />
          <Property name="ConstraintsInfo" />
        </ExposedProperties>
      </SubProxy>
      <SubProxy>
        <Proxy name="Widget" proxygroup="dual_sheet_widgets" proxyname="FreeformSheetWidget" />
      </SubProxy>
    </NewWidgetRepresentationProxy>
    <NewWidgetRepresentationProxy name="FeatureGraphEditWidgetRepresentation" class="vtk3DWidgetRepresentation">
      <IntVectorProperty name="Enabled" command="SetEnabled" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <SubProxy>
        <Proxy name="Prop" proxygroup="dual_sheet_widgets" proxyname="FeatureGraphEditRepresentation" />
        <ExposedProperties>
          <Property name="Visibility" />
        </ExposedProperties>
      </SubProxy>
      <SubProxy>
        <Proxy name="Widget" proxygroup="dual_sheet_widgets" proxyname="FeatureGraphEditWidget" />
      </SubProxy>
    </NewWidgetRepresentationProxy>
    <NewWidgetRepresentationProxy name="CylinderStrokeWidgetRepresentation" class="vtk3DWidgetRepresentation">
      <IntVectorProperty name="Enabled" command="SetEnabled" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <SubProxy>
        <Proxy name="Prop" proxygroup="dual_sheet_widgets" proxyname="CylinderStrokeRepresentation" />
        <ExposedProperties>
          <Property name="Visibility" />
          <Property name="PlaceWidget" />
          <Property name="Center" />
          <Property name="CenterInfo" />
          <Property name="Axis" />
          <Property name="AxisInfo" />
          <Property name="Radius" />
          <Property name="RadiusInfo" />
        </ExposedProperties>
      </SubProxy>
      <SubProxy>
        <Proxy name="Widget" proxygroup="dual_sheet_widgets" proxyname="SheetStrokeWidget" />
      </SubProxy>
    </NewWidgetRepresentationProxy>
    <NewWidgetRepresentationProxy name="SketchStrokeWidgetRepresentation" class="vtk3DWidgetRepresentation">
      <IntVectorProperty name="Enabled" command="SetEnabled" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
      </IntVectorProperty>
      <SubProxy>
        <Proxy name="Prop" proxygroup="dual_sheet_widgets" proxyname="SketchStrokeRepresentation" />
        <ExposedProperties>
          <Property name="Visibility" />
          <Property name="PlaceWidget" />
          <Property name="Origin" />
          <Property name="OriginInfo" />
          <Property name="Normal" />
          <Property name="NormalInfo" />
          <Property name="Up" />
          <Property name="UpInfo" />
          <Property name="Constraints" />
          <Property name="ConstraintsInfo" />
        </ExposedProperties>
      </SubProxy>
      <SubProxy>
        <Proxy name="Widget" proxygroup="dual_sheet_widgets" proxyname="SheetStrokeWidget" />
      </SubProxy>
    </NewWidgetRepresentationProxy>
  </ProxyGroup>

  <ProxyGroup name="dual_sheet_functions">
    <Proxy group="implicit_functions" name="Plane" />
    <Proxy group="implicit_functions" name="Sphere" />
    <Proxy group="implicit_functions" name="Cylinder" />
    <Proxy group="implicit_functions" name="HermiteRBF" />
    <Proxy group="implicit_functions" name="SketchRBF" />
    <Proxy group="implicit_functions" name="StrokeCylinder" />
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="OFFReader" class="vtkOFFReader" label="OFF Surface Reader">
      <Documentation short_help="Reads an OFF triangle surface.">Reads an OFF surface; polygons are fan-triangulated.</Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files" />
        <Documentation>The OFF file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="OFF Surface" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="DualSheetConfigurationReader" class="vtkDualSheetConfigurationReader"
                 label="Dual Sheet Configuration Reader">
      <Documentation short_help="Reads a dual-sheet configuration (JSON).">
        Reads a versioned dual-sheet configuration: its surface (OFF, STL, OBJ, PLY, VTP) is checked and
        tetrahedralized, the feature graph and 4-RoSy field computed, and every sheet discretized over the tets.
        Output 0: domain with all sheets; 1: feature graph; 2: boundary with the orientation field.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files" />
        <Documentation>The .json sheet configuration.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TargetEdgeLength" command="SetTargetEdgeLength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Target tet edge length; 0 uses the file's value (or the diagonal / 25).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TetsAcrossWalls" command="SetTetsAcrossWalls" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>If positive (it overrides the file's tets_across_walls): where the material is thinner than this many tets of the target edge length (measured straight inward from each boundary triangle), the tets there are made smaller so that this many fit across it (a TetGen sizing function); never below a tenth of the target edge. Walls and plates thinner than the tets then get sheets inside them without a finer mesh everywhere.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumTets" command="SetMaximumTets" number_of_elements="1" default_values="2e7" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" />
        <Documentation>A tet edge length that needs more tets than this (at least volume / regular tet) is refused before TetGen runs.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TetGenTimeLimit" command="SetTetGenTimeLimit" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>If positive, TetGen (run as its own process, dsm-tetgen) is stopped after this many seconds and the filter says so.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Domain" index="0" />
      <OutputPort name="Feature Graph" index="1" />
      <OutputPort name="Orientation Field" index="2" />
      <Hints>
        <ReaderFactory extensions="json" file_description="Dual Sheet Configuration" />
        <!-- The orientation field is there to inspect, not to cover the model on opening. -->
        <View type="None" port="2" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="DualSheetDomain" class="vtkDualSheetDomain" label="Dual Sheet Domain">
      <Documentation short_help="Checks, tetrahedralizes and analyses a closed surface.">
        Domain preparation (paper section 4): checks that the surface is closed, 2-manifold, consistently
        oriented and free of degenerate and self-intersecting triangles; tetrahedralizes it with TetGen;
        extracts the feature graph (section 4.1.2); computes a 4-RoSy field on the boundary.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>A closed triangle surface.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="FeatureAngle" command="SetFeatureAngle" number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>Dihedral angle (degrees) above which an edge is sharp.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetEdgeLength" command="SetTargetEdgeLength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Target tet edge length; 0 uses the bounding-box diagonal / 25.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TetsAcrossWalls" command="SetTetsAcrossWalls" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>If positive: where the material is thinner than this many tets of the target edge length (measured straight inward from each boundary triangle), the tets there are made smaller so that this many fit across it (a TetGen sizing function); never below a tenth of the target edge. Walls and plates thinner than the tets then get sheets inside them without a finer mesh everywhere. 0: the same size everywhere.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumTets" command="SetMaximumTets" number_of_elements="1" default_values="2e7" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" />
        <Documentation>A tet edge length that needs more tets than this (at least volume / regular tet) is refused before TetGen runs.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TetGenTimeLimit" command="SetTetGenTimeLimit" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>If positive, TetGen (run as its own process, dsm-tetgen) is stopped after this many seconds and the filter says so.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AddedArcEdges" command="AddArcEdge" clean_command="RemoveAllArcEdges" repeat_command="1"
                         number_of_elements_per_command="2" number_of_elements="0" panel_visibility="advanced">
        <Documentation>Surface edges (vertex ID pairs) made into feature edges.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AddedNodes" command="AddNode" clean_command="RemoveAllNodes" repeat_command="1"
                         number_of_elements_per_command="1" number_of_elements="0" panel_visibility="advanced">
        <Documentation>Vertices on feature arcs made into feature nodes (splitting the arc).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemovedNodes" command="AddRemovedNode" clean_command="RemoveAllRemovedNodes" repeat_command="1"
                         number_of_elements_per_command="1" number_of_elements="0" panel_visibility="advanced">
        <Documentation>Feature nodes of exactly two arcs to remove (merging the arcs).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IsolatedNodes" command="AddIsolatedNode" clean_command="RemoveAllIsolatedNodes" repeat_command="1"
                         number_of_elements_per_command="1" number_of_elements="0" panel_visibility="advanced">
        <Documentation>Vertices made into feature nodes on no arc.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemovedArcEdges" command="AddRemovedArcEdge" clean_command="RemoveAllRemovedArcEdges" repeat_command="1"
                         number_of_elements_per_command="2" number_of_elements="0" panel_visibility="advanced">
        <Documentation>Surface edges (vertex ID pairs) of feature arcs to drop: each drops its whole arc (the nodes it leaves with two arcs or none go too).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Feature Graph Tool" panel_widget="dsm_feature_graph_tool">
        <Property name="AddedArcEdges" function="AddedArcEdges" />
        <Property name="AddedNodes" function="AddedNodes" />
        <Property name="RemovedNodes" function="RemovedNodes" />
        <Property name="IsolatedNodes" function="IsolatedNodes" />
        <Property name="RemovedArcEdges" function="RemovedArcEdges" />
      </PropertyGroup>
      <OutputPort name="Tets" index="0" />
      <OutputPort name="Feature Graph" index="1" />
      <OutputPort name="Orientation Field" index="2" />
      <Hints>
        <ShowInMenu category="Dual Sheet Meshing" />
        <!-- The boundary with the field would cover the tets and the sheets: shown on demand. -->
        <View type="None" port="2" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="SuggestSheets" class="vtkSuggestSheets" label="Suggest Sheets">
      <Documentation short_help="Proposes a starting design for a Dual Sheet Domain.">
        A starting design from the surface and its feature graph alone (dsm-suggest does the same): a frame from the
        sharp edges, planes and cylinders around circular rims, a plane across each axis, then the checks' suggested
        sheets one by one, each kept only where it leaves fewer violations. The output is the domain with those sheets,
        as Dual Sheet Intersect takes it; a design that does not pass is still output, with a warning naming what is left.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Documentation>Dual Sheet Domain's tets (its output 0); sheets already on it are not kept.</Documentation>
      </InputProperty>
      <InputProperty name="FeatureGraph" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>Dual Sheet Domain's feature graph (its output 1).</Documentation>
      </InputProperty>
      <IntVectorProperty name="MaximumRounds" command="SetMaximumRounds" number_of_elements="1" default_values="150">
        <IntRangeDomain name="range" min="1" max="10000" />
        <Documentation>Checks to run at most, each of one candidate design.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CandidatesPerRound" command="SetCandidatesPerRound" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100" />
        <Documentation>Suggestions checked per round; the one that leaves the fewest violations (then the fewest thin-layer and node-near-sheet warnings) is taken. 1 takes the first that leaves no more violations.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TwoSteps" command="SetTwoSteps" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Where every suggestion of a round leaves more violations, the least bad of them is tried with each of the suggestions it leaves, and the pair is taken if it leaves fewer violations than the round began with.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumSheets" command="SetMaximumSheets" number_of_elements="1" default_values="40">
        <IntRangeDomain name="range" min="3" max="1000" />
        <Documentation>Sheets at most.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmallestGapTets" command="SetSmallestGapTets" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1000" />
        <Documentation>Feature levels (or rim radii) this many mean tet edges apart or more get a sheet between them; closer ones are left to the checks' suggestions.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Valid" command="GetValid" number_of_elements="1" default_values="0" information_only="1">
        <Documentation>1 when the design passes C1-C4 and D1-D6.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SuggestedSheets" command="GetSuggestedSheets" number_of_elements="1" information_only="1">
        <Documentation>The design's sheets, as a configuration's "sheets" array.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Steps" command="GetSteps" number_of_elements="1" information_only="1">
        <Documentation>What was added or taken back, and why, a line each.</Documentation>
      </StringVectorProperty>
      <OutputPort name="Domain" index="0" />
      <OutputPort name="Sheet Surfaces" index="1" />
      <Hints><ShowInMenu category="Dual Sheet Meshing" /></Hints>
    </SourceProxy>

    <SourceProxy name="AddSuggestedSheet" class="vtkAddSuggestedSheet" label="Add Suggested Sheet">
      <Documentation short_help="Adds the sheet a diagnostic suggests.">
        The design's next step from its diagnostics: adds, as Dual Sheet would, the sheet a diagnostic of Dual Sheet
        Intersect suggests (its SuggestedSheet: for D4 a plane across the arc, for D1-D3, C4 and a region meeting the
        boundary twice a plane between the two things that must be apart; for C1 one of the two sheets that is a plane
        (the later if both are), turned to meet the other at 90 degrees, which takes that sheet's place, ID and all). Apply it to the last sheet, with the
        Intersect's diagnostics as the second input; picking a diagnostic marker prints its index. The toolbar's
        Add Suggested Sheet button does this for the picked marker, as an editable Dual Sheet where it can.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Documentation>The domain with the sheets so far (the last Dual Sheet's output).</Documentation>
      </InputProperty>
      <InputProperty name="Diagnostics" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>Dual Sheet Intersect's diagnostics (its output 1).</Documentation>
      </InputProperty>
      <IntVectorProperty name="DiagnosticIndex" command="SetDiagnosticIndex" number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" />
        <Documentation>The diagnostic whose sheet is added (its point ID in the diagnostics output); -1: the first that suggests one.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="AddedSheet" command="GetAddedSheet" number_of_elements="1" information_only="1">
        <Documentation>The sheet added, as a configuration "sheets" entry.</Documentation>
      </StringVectorProperty>
      <OutputPort name="Domain" index="0" />
      <OutputPort name="Sheet Surface" index="1" />
      <Hints><ShowInMenu category="Dual Sheet Meshing" /></Hints>
    </SourceProxy>

    <SourceProxy name="DualSheet" class="vtkDualSheet" label="Dual Sheet">
      <Documentation short_help="Adds an implicit-function dual sheet to a domain.">
        A dual sheet (paper section 3) as the zero set of an implicit function, discretized over the domain's tets
        (section 5.2). Chain one after another; each adds its values. Output 1 is the sheet's surface inside the domain.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Documentation>A domain (Dual Sheet Domain, a configuration, or another sheet).</Documentation>
      </InputProperty>
      <ProxyProperty name="SheetFunction" command="SetImplicitFunction" label="Sheet Function">
        <ProxyListDomain name="proxy_list"><Group name="dual_sheet_functions" default="Plane" /></ProxyListDomain>
        <Documentation>The sheet's implicit function; its positive side is the front.</Documentation>
      </ProxyProperty>
      <IntVectorProperty name="SheetId" command="SetSheetId" number_of_elements="1" default_values="-1">
        <Documentation>The ID diagnostics name; -1 numbers sheets along the chain (0, 1, 2, ...).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SheetName" command="SetSheetName" number_of_elements="1" default_values="">
        <Documentation>A name for the sheet.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="FrontSubdivisions" command="SetFrontSubdivisions" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>Layout-edge subdivisions on the front side (paper section 4.2).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BackSubdivisions" command="SetBackSubdivisions" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>Layout-edge subdivisions on the back side (paper section 4.2).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Domain" index="0" />
      <OutputPort name="Sheet Surface" index="1" />
      <Hints><ShowInMenu category="Dual Sheet Meshing" /></Hints>
    </SourceProxy>

    <SourceProxy name="BoundaryOffsetSheet" class="vtkBoundaryOffsetSheet" label="Boundary Offset Sheet">
      <Documentation short_help="A dual sheet at a distance inside the boundary.">
        The sheet parallel to the boundary at a given distance inside it (the paper's future work, section 9),
        for boundary layers. Front: toward the boundary.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Documentation>A domain.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Distance" command="SetDistance" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Distance from the boundary.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SheetId" command="SetSheetId" number_of_elements="1" default_values="-1">
        <Documentation>The ID diagnostics name; -1 numbers sheets along the chain.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SheetName" command="SetSheetName" number_of_elements="1" default_values="">
        <Documentation>A name for the sheet.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="FrontSubdivisions" command="SetFrontSubdivisions" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>Layout-edge subdivisions on the front side.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BackSubdivisions" command="SetBackSubdivisions" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>Layout-edge subdivisions on the back side.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Domain" index="0" />
      <OutputPort name="Sheet Surface" index="1" />
      <Hints><ShowInMenu category="Dual Sheet Meshing" /></Hints>
    </SourceProxy>

    <SourceProxy name="DualSheetIntersect" class="vtkDualSheetIntersect" label="Dual Sheet Intersect">
      <Documentation short_help="Topology extraction and configuration checks C1-C4, D1-D6.">
        Intersects all sheets in every tet (paper section 5): dual vertices with cell codes, intersection curves,
        sheet patches colored by edge code, dual cells with vertex codes; checks C1-C4 and, with a feature graph,
        D1-D4 (sections 4.1.1, 4.1.2) and D5 (ours: an arc along two sides of one boundary layout quad, whose
        corner is flat). Output 1 lists each violation at its location with the IDs involved.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Documentation>A domain with its sheets.</Documentation>
      </InputProperty>
      <InputProperty name="FeatureGraph" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Hints><Optional /></Hints>
        <Documentation>The domain's feature graph (output 1 of Dual Sheet Domain); enables D1-D5 (D6 runs without it, with every boundary edge taken as smooth).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MinimumAngle" command="SetMinimumAngle" number_of_elements="1" default_values="-1">
        <Documentation>C1 and D5 threshold in degrees; -1 uses the configuration's value (20 by default).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="C2Distance" command="SetC2Distance" number_of_elements="1" default_values="-1">
        <Documentation>C2 threshold distance; -1 uses the configuration's value (the mean tet edge length by default).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ComputeSheetPatches" command="SetComputeSheetPatches" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Compute the sheet patches (for viewing only).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Dual Structure" index="0" />
      <OutputPort name="Diagnostics" index="1" />
      <Hints><ShowInMenu category="Dual Sheet Meshing" /></Hints>
    </SourceProxy>

    <SourceProxy name="HexLayoutExtract" class="vtkHexLayoutExtract" label="Hex Layout Extract">
      <Documentation short_help="The hex layout of a valid sheet configuration.">
        One hex per dual vertex, one vertex per dual cell (paper sections 3 and 5.2), positively oriented, with
        element codes, edge valences and singular-edge flags. Refuses an invalid configuration.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkMultiBlockDataSet" /></DataTypeDomain>
        <Documentation>Dual Sheet Intersect's dual structure.</Documentation>
      </InputProperty>
      <OutputPort name="Layout" index="0" />
      <OutputPort name="Layout Edges" index="1" />
      <Hints><ShowInMenu category="Dual Sheet Meshing" /></Hints>
    </SourceProxy>

    <SourceProxy name="DualSheetRefine" class="vtkDualSheetRefine" label="Dual Sheet Refine">
      <Documentation short_help="Refined tets conforming to every sheet (section 7.1).">
        Builds the PLC of Algorithm 1 (the tets' cross-sections by the sheets, split recursively by the other sheets,
        and the boundary split the same way) and tetrahedralizes it with TetGen, one region attribute per dual cell.
        Output 0: refined tets with DualCellId and VertexCode; output 1: the PLC facets.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Documentation>A domain with its sheets.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="SnapFraction" command="SetSnapFraction" number_of_elements="1" default_values="0.02"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.25" />
        <Documentation>Crossings nearer a tet vertex than this fraction of the edge snap onto it (no slivers).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusEdgeRatio" command="SetRadiusEdgeRatio" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>TetGen quality bound for the refined tets; 0 adds no quality points.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Refined Tets" index="0" />
      <OutputPort name="PLC Facets" index="1" />
      <Hints><ShowInMenu category="Dual Sheet Meshing" /></Hints>
    </SourceProxy>

    <SourceProxy name="HarmonicPrimalize" class="vtkHarmonicPrimalize" label="Harmonic Primalize">
      <Documentation short_help="The all-hex mesh of a valid sheet configuration (sections 6, 7).">
        Refines the tets along the sheets (section 7.1), maps every dual face onto a regular polygon (6.1) and every
        dual cell onto its reference polyhedron (6.2, 6.3) by harmonic maps, and fills each regular subregion with a
        lattice whose shared vertices are merged by weighted handles (7.2). Each sheet's front/back subdivisions set
        the lattice; changing them reuses the maps. Output cells: LayoutCell and DualCell (element codes, one
        component per sheet: +1 front, -1 back), LayoutCellId, ScaledJacobian; points: LayoutElement. Only numeric
        arrays, so that meshio and solver converters read a saved mesh. The validation report is the Report property.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Documentation>A domain with its sheets (a valid configuration).</Documentation>
      </InputProperty>
      <InputProperty name="FeatureGraph" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Hints><Optional /></Hints>
        <Documentation>The domain's feature graph: its nodes become hex vertices and its arcs runs of hex edges (section 6.4).</Documentation>
      </InputProperty>
      <IntVectorProperty name="SubdivisionOverride" command="SetSubdivisionOverride" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="64" />
        <Documentation>If positive, this many subdivisions on both sides of every sheet instead of the sheets' own.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TargetEdgeLength" command="SetTargetEdgeLength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>If positive (and no override), every sheet side is subdivided for hex edges of about this length (section 4.2).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>Final adjustment (section 4.3): sweeps of smoothing that keep boundary vertices on the surface and feature vertices on their arcs, and never lower the worst scaled Jacobian around a vertex; they run only where the shape optimization keeps nothing (a mesh with hexes still below the Minimum Scaled Jacobian). 0 turns off these sweeps only: feature recovery and the untangling of hexes below the Minimum Scaled Jacobian always run.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShapeOptimizationRounds" command="SetShapeOptimizationRounds" number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>Final adjustment: rounds of shape optimization of the valid mesh (the untangling's energy continued as a smoother, all vertices at once, each on its surface or arc), each of at most 400 L-BFGS iterations (enough to converge); it stops at the first round that does not raise the mean scaled Jacobian and never lowers the worst. 0 turns it off (then the smoothing sweeps run).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NestedStartHexes" command="SetNestedStartHexes" number_of_elements="1" default_values="20000" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Final adjustment: a lattice of more hexes than this starts from the lattice at half the subdivisions, adjusted first (and itself started so), its moves interpolated, so that the shape optimization's iterations do not grow with the subdivisions. 0 turns it off.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="WarmStart" command="SetWarmStart" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Final adjustment: when only subdivisions changed (the maps are reused), start from the last run's adjustment, its moves interpolated into the new lattice, where no nested start does: fandisk's re-subdivision takes 0.9 s instead of 3.4 s at about the same quality. The mesh then depends on the run before, so this is off by default (the same input gives the same mesh). A run's adjustment is kept only while this is on: the first run after turning it on starts from the lattice.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumScaledJacobian" command="SetMinimumScaledJacobian" number_of_elements="1" default_values="0.001" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.999" />
        <Documentation>Hexes whose scaled Jacobian is below this are degenerate: the mesh is not valid and not output.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AllowMissingFeatures" command="SetAllowMissingFeatures" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>A mesh that misses feature nodes or arcs is not output unless this is on (then a warning names them by node and arc ID).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LocalRefinementRounds" command="SetLocalRefinementRounds" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="8" />
        <Documentation>Where the tets cannot represent a dual face (it is not a disk after every attempt of the conforming refinement), the domain's tets around it are split and the sheets evaluated again from their definitions, at most this many times; 0 reports the error instead. Sheets without a definition the configuration file can hold (a plain implicit function) are never refined so.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemeshFoldedCells" command="SetRemeshFoldedCells" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Where a dual cell's 3D map still folds after its refinement, the cell is remeshed inside its faces (TetGen, its faces' triangles kept, so the 2D maps and the neighbouring cells do not change) and mapped again; the maps are made again when this changes. Off by default: it makes the cylinder O-grid's maps injective (45 folded map tets to 0) but on fandisk leaves 18 of 52, with a lower worst hex and slower 3D maps. Without it, a mesh refused for a hex below the Minimum Scaled Jacobian is made again from the folded cells remeshed (the cached maps stay as they are). The Timings property reports the map tets still inverted and any such second try.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumHexes" command="SetMaximumHexes" number_of_elements="1" default_values="2e7" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1" />
        <Documentation>Subdivisions that would make more hexes than this are refused before the lattice is made.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="QualityThreshold" command="SetQualityThreshold" number_of_elements="1" default_values="0.3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.999" />
        <Documentation>The report counts the hexes below this scaled Jacobian (it does not decide validity).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Report" command="GetReport" number_of_elements="1" information_only="1">
        <Documentation>The last mesh's validation against the input surface and its features (also of a refused mesh).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Timings" command="GetTimings" number_of_elements="1" information_only="1">
        <Documentation>The last run's stages, one line each, with their seconds ("maps reused" where re-subdivision
          reused them; in a parallel run, how the 3D maps were shared by the ranks).</Documentation>
      </StringVectorProperty>
      <Hints><ShowInMenu category="Dual Sheet Meshing" /></Hints>
    </SourceProxy>

    <SourceProxy name="HexLayoutPreview" class="vtkHexLayoutPreview" label="Hex Layout Preview">
      <Documentation short_help="The hex edges on the sheets and the boundary, and one sheet's two sides (section 4.2).">
        Layout preview of Harmonic Primalize's mesh. Output 0: the quads on the dual sheets and on the boundary (cell
        array Sheet; -1 is the boundary): shown as Surface With Edges they are the final hex edges on the sheets.
        Output 1: the selected sheet's boundary loop drawn twice, just in front of and just behind the sheet (cell
        array Side: +1 front, -1 back), so that its front and back subdivisions can be told apart. Changing
        subdivisions upstream updates it at once: the primalization reuses its maps.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Documentation>A hex mesh from Harmonic Primalize (it carries each hex's dual cell).</Documentation>
      </InputProperty>
      <IntVectorProperty name="SelectedSheet" command="SetSelectedSheet" number_of_elements="1" default_values="-1">
        <Documentation>The sheet whose loop is drawn: its position in the element codes (the order of the sheets); -1 draws none.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LoopOffset" command="SetLoopOffset" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="0.1" />
        <Documentation>How far the loop's two copies are from the sheet, relative to the bounding-box diagonal.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Sheet And Boundary Quads" index="0" />
      <OutputPort name="Selected Sheet Sides" index="1" />
      <Hints><ShowInMenu category="Dual Sheet Meshing" /></Hints>
    </SourceProxy>

    <SourceProxy name="HexVertexMove" class="vtkHexVertexMove" label="Move Hex Vertex">
      <Documentation short_help="Drags one hex vertex and keeps the mesh valid (section 4.3).">
        Final adjustment by hand: moves the vertex PointId toward the target (drag the handle). A boundary vertex stays
        on the surface and an arc vertex on its arc; a feature node does not move. The vertex goes as far as every hex
        around it keeps the minimum scaled Jacobian, then its neighbours are smoothed. Connect the domain and its
        feature graph so that the surface and the features are the input's (without them, the mesh's own boundary).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Documentation>An all-hex mesh (Harmonic Primalize's output).</Documentation>
      </InputProperty>
      <InputProperty name="Domain" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Hints><Optional /></Hints>
        <Documentation>The domain the mesh was made for: its boundary is the surface boundary vertices stay on.</Documentation>
      </InputProperty>
      <InputProperty name="FeatureGraph" command="SetInputConnection" port_index="2">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Hints><Optional /></Hints>
        <Documentation>The domain's feature graph: arc vertices stay on their arcs, nodes stay.</Documentation>
      </InputProperty>
      <IdTypeVectorProperty name="PointId" command="SetPointId" number_of_elements="1" default_values="-1">
        <Documentation>The hex vertex to move (its ID in the spreadsheet or a point selection); -1 moves nothing.</Documentation>
      </IdTypeVectorProperty>
      <DoubleVectorProperty name="TargetPosition" command="SetTargetPosition" number_of_elements="3" default_values="0 0 0">
        <Documentation>Where the vertex should go; the handle in the view sets it.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumScaledJacobian" command="SetMinimumScaledJacobian" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>The vertex stops where a hex around it would fall below this scaled Jacobian.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="LocalSmoothingIterations" command="SetLocalSmoothingIterations" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>Sweeps of smoothing over the moved vertex's neighbours afterwards.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Target" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="TargetPosition" />
      </PropertyGroup>
      <Hints><ShowInMenu category="Dual Sheet Meshing" /></Hints>
    </SourceProxy>

    <SourceProxy name="HexMeshValidator" class="vtkHexMeshValidator" label="Hex Mesh Validator">
      <Documentation short_help="Checks that a grid is a valid all-hex mesh.">
        All cells hexahedra, conforming, closed 2-manifold boundary, no duplicate points, scaled Jacobians
        (as Verdict computes them) at least Minimum Scaled Jacobian. Adds ScaledJacobian and the report's figures as
        numeric field data (Valid, MinScaledJacobian, Percentile5ScaledJacobian, BelowQualityThreshold, ...); the text
        is the Report property. Output 2, Scaled Jacobian Histogram, is a table of the hexes per bin (&lt;=0, 0-0.1,
        ..., 0.9-1), shown as a bar chart: in its Properties, X Array BinCenter and the series Hexes (or Fraction).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Documentation>A hex mesh.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MinimumScaledJacobian" command="SetMinimumScaledJacobian" number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="0.999" />
        <Documentation>Hexes whose scaled Jacobian is below this are degenerate: the mesh is not valid.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="QualityThreshold" command="SetQualityThreshold" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0" max="0.999" />
        <Documentation>The report counts the hexes below this scaled Jacobian (BelowQualityThreshold; it does not decide validity).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Report" command="GetReport" number_of_elements="1" information_only="1">
        <Documentation>The last validation's report (after an update).</Documentation>
      </StringVectorProperty>
      <OutputPort name="Mesh" index="0" />
      <OutputPort name="Scaled Jacobian Histogram" index="1" />
      <Hints>
        <ShowInMenu category="Dual Sheet Meshing" />
        <View type="XYBarChartView" port="1" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="writers">
    <WriterProxy name="DualSheetConfigurationWriter" class="vtkDualSheetConfigurationWriter"
                 label="Dual Sheet Configuration Writer">
      <Documentation short_help="Saves the sheet configuration (JSON) of a domain with sheets.">
        Writes the configuration file the Dual Sheet Configuration Reader opens: the domain's settings, its
        diagnostic thresholds and every sheet (type, parameters, ID, name, subdivisions). The domain's boundary is
        written next to it as an .off file of the same name. Save the output of the last Dual Sheet filter.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Documentation>A domain with sheets.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .json file to write.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0" />
        <Property name="FileName" show="0" />
        <WriterFactory extensions="json" file_description="Dual Sheet Configuration" />
      </Hints>
    </WriterProxy>
    <WriterProxy name="HexMeshWriter" class="vtkHexMeshWriter" label="Dual Sheet Hex Mesh for Solvers" supports_parallel="1">
      <Documentation short_help="Saves a hex mesh with its boundary patches and groups for a solver.">
        Writes the output of Harmonic Primalize (or of the Hex Mesh Validator after it) with its boundary: every
        surface patch (the input surface split by the feature arcs; IDs as the feature graph's Patches array and
        dsm-layout --features list them) as a named set patch_ID, and every group of the configuration's
        "boundary_groups" by its name. The format follows the extension: .exo/.e Exodus II (element block "volume",
        side sets and node sets), .msh Gmsh 4.1 (physical groups), .inp Abaqus (*SURFACE and *NSET), .cgns CGNS
        (boundary conditions by family).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Documentation>A hex mesh from Harmonic Primalize (it carries the cell array BoundaryPatch).</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The file to write; its extension chooses the format.</Documentation>
      </StringVectorProperty>
      <Hints>
        <Property name="Input" show="0" />
        <Property name="FileName" show="0" />
        <WriterFactory extensions="exo e msh inp cgns" file_description="Dual Sheet Hex Mesh for Solvers" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
