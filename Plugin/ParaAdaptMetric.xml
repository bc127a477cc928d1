<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MetricConformity" class="vtkMetricConformityFilter" label="Metric Conformity">
      <Documentation short_help="Edge lengths and quality in a metric, and mesh validity."
                     long_help="Reports how well a tetrahedral mesh conforms to a metric field.">
        Computes, for a tetrahedral mesh with a metric point array, the figures of the
        field's standard report (UGAWG benchmark): counts of vertices, edges, faces and
        tets, the edge lengths in the metric (range, share in [0.71, 1.41], histogram)
        and the mean-ratio quality (range, histogram). It also checks validity: tets of
        non-positive volume (exact orientation), faces of more than two tets, boundary
        faces without a surface triangle, faces whose two tets lie on the same side, and
        surface triangles that are no tet face. The first output is the mesh with the cell
        arrays quality, volume, shortest_edge and longest_edge (each tet's edges in the
        metric); the second a table of the two histograms with the counts as field data. Under MPI, entities shared by pieces are counted once.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>A tetrahedral mesh (VTK_TETRA, with optional VTK_TRIANGLE surface cells).</Documentation>
      </InputProperty>
      <StringVectorProperty name="Metric" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="0;0;0;0;metric" default_values_delimiter=";">
        <ArrayListDomain name="array_list" attribute_type="Tensors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The metric point array: 6 components (XX, YY, ZZ, XY, YZ, XZ), 9 (full tensor)
          or 1 (an isotropic size h, the metric being h^-2 I).
        </Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="PrintReport" command="SetPrintReport"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Print the report on the root process after each update.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Mesh" index="0"/>
      <OutputPort name="Histograms" index="1"/>
      <Hints>
        <ShowInMenu category="Mesh Adaptation"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="AnalyticMetric" class="vtkAnalyticMetricFilter" label="Analytic Metric">
      <Documentation short_help="Evaluates an analytic benchmark metric at the points."
                     long_help="Adds the point array metric from an analytic benchmark field.">
        Adds a 6-component point array named metric (XX, YY, ZZ, XY, YZ, XZ) holding one of
        the UGAWG benchmark metrics (cube-linear, polar-1, polar-2) or a uniform isotropic
        metric of size 0.1. With a Complexity C greater than 0, the field is scaled by the
        one constant for which the integral of sqrt(det M) over the unit cube is C (computed
        by quadrature of the analytic field, so every adaptation of a loop sees the same
        field).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>Any point set; the metric is evaluated at its points.</Documentation>
      </InputProperty>
      <StringVectorProperty name="MetricName" command="SetMetricName"
                            number_of_elements="1" default_values="cube-linear">
        <StringListDomain name="list">
          <String value="cube-linear"/>
          <String value="polar-1"/>
          <String value="polar-2"/>
          <String value="uniform"/>
        </StringListDomain>
        <Documentation>The analytic field.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Complexity" command="SetComplexity"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Target complexity (integral of sqrt(det M) over the unit cube); 0 leaves the
          field as defined. A well adapted mesh has about 6 to 10 tets per unit of complexity.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Mesh Adaptation"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="SolutionMetric" class="vtkSolutionMetricFilter" label="Solution Metric">
      <Documentation short_help="A metric from a solution field: the multiscale Lp metric of its Hessian."
                     long_help="Adds the point array metric that controls the Lp norm of a field's interpolation error.">
        Points that one global id names more than once on a rank (the pieces of a .pvtu
        read on fewer ranks) are merged first, so the output may have fewer points.
        Adds a 6-component point array named metric (XX, YY, ZZ, XY, YZ, XZ) from a point
        scalar field u: M = D det(|H|)^(-1/(2p+3)) |H|, H the Hessian of u recovered at
        every point by a least-squares quadratic fit over its neighbours, |H| with positive
        eigenvalues, p the Norm, and D the factor that gives the metric the target
        Complexity (the integral of sqrt(det M), about the number of vertices of the adapted
        mesh). Sizes are clipped to [Hmin, Hmax] when set, the complexity kept. Under MPI the
        complexity is that of the whole mesh, and each piece is fitted with two layers of
        ghost cells: the metric does not depend on the number of processes. With More
        Solutions, the metric serves every field: each field's |H| is divided by its range
        over the mesh and the fields' tensors are intersected at every point before the Lp
        weighting.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>A tetrahedral mesh with the solution as a point array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Solution" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="0;0;0;0;solution" default_values_delimiter=";">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The solution: a 1-component point array (default name: solution).</Documentation>
        <Hints>
          <!-- The XML default stands: otherwise the domain picks the first point array,
               often the reader's GlobalPointIds, and the metric would fit the numbering. -->
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <StringVectorProperty name="MoreSolutions" command="AddSolution" clean_command="ClearSolutions"
                            repeat_command="1" number_of_elements_per_command="1"
                            number_of_elements="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>More 1-component point arrays whose interpolation error the metric must control too, each relative to its own range (none by default).</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="Norm" command="SetNorm" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="1"/>
        <Documentation>
          p of the Lp norm of the interpolation error that the metric minimises (2: the
          usual choice; larger values refine discontinuities less and smooth regions more).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Complexity" command="SetComplexity"
                            number_of_elements="1" default_values="10000">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Target complexity of the whole mesh (integral of sqrt(det M)): about the number of
          vertices of the adapted mesh, which has 6 to 10 tets per unit.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Hmin" command="SetHmin" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smallest size (0: no bound).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Hmax" command="SetHmax" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest size (0: the diagonal of the mesh's bounding box).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Mesh Adaptation"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MetricWork" class="vtkMetricWorkFilter" label="Metric Work">
      <Documentation short_help="Remeshing work of every element, from the metric."
                     long_help="Estimates the work the remesher will do on each element (static load balancing).">
        Adds the cell array work, the estimated remeshing work of each element for the
        metric (section 2.1 of Loseille, Menier, Alauzet, IMR 2015). Anisotropic (formula
        (1)): 3 (d_M + d_MK) - 2 d_MI, with the densities d = |K| sqrt(det) of the metric on
        the element M (log-Euclidean mean of its vertex metrics), of the element's natural
        metric M_K, and of their common part M_I (in the basis that reduces both, the smaller
        of their values on each axis; see Documentation/Filters.md). Isotropic: max(d_M/d_MK, d_MK/d_M) - 1.
        Density: d_M alone (the baseline of the paper's Table 1). Surface triangles get the
        same formulas with the metric restricted to their plane. Feed the work to Mesh
        Partition.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>A tetrahedral mesh with a metric point array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Metric" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="0;0;0;0;metric" default_values_delimiter=";">
        <ArrayListDomain name="array_list" attribute_type="Tensors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The metric point array (6, 9 or 1 components).</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Anisotropic"/>
          <Entry value="1" text="Isotropic"/>
          <Entry value="2" text="Density"/>
        </EnumerationDomain>
        <Documentation>The work formula.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Mesh Adaptation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
