<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MeshPartition" class="vtkMeshPartitionFilter" label="Mesh Partition">
      <Documentation short_help="Splits a tet mesh into parts of equal work."
                     long_help="Work-balanced partition by Hilbert, BFS or BFS-with-restart order, with the connected-components correction.">
        Adds the cell array partition. The elements are ordered (Hilbert: along the Hilbert
        curve by their first vertex, for the initial domain; BFS: a breadth-first front;
        BFSRestart: a new front for each part, for interface meshes; BFSRestartHilbert, ours:
        each new front starts at the first free element in Hilbert order, which leaves fewer
        stray pieces and interface faces), the ordered list is cut
        into parts of equal total work (the cell array work from Metric Work; without it
        every tet counts 1), and the stray connected components of each part are merged into
        the neighbouring part of least work (section 2 of Loseille, Menier, Alauzet, IMR
        2015). The number of parts is independent of the number of processes. Under MPI the
        Hilbert partition is the same for any number of processes; BFS methods partition each
        process's piece. Field data: part_work, components_before, components_after and
        interface_faces per part.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="cell" number_of_components="1" optional="1"/>
        <Documentation>A tetrahedral mesh, with a work cell array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Work" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="0;0;0;1;work" default_values_delimiter=";">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array"
                         none_string="None (unit work)">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The work cell array (non-negative); none: every tet counts 1.</Documentation>
        <Hints>
          <!-- The XML default stands: a filter made in a script before its input has run
               sees no arrays, and the domain would pick "None" (unit work) instead. -->
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Hilbert"/>
          <Entry value="1" text="BFS"/>
          <Entry value="2" text="BFSRestart"/>
          <Entry value="3" text="BFSRestartHilbert"/>
        </EnumerationDomain>
        <Documentation>The element order: Hilbert for the initial domain, BFSRestart (the paper's) or BFSRestartHilbert (ours, fewer interface faces) for interface meshes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfParts" command="SetNumberOfParts"
                         number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Number of parts, independent of the number of processes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Redistribute" command="SetRedistribute"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Move cells so that each process holds whole parts.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Mesh Adaptation"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="InterfaceExtraction" class="vtkInterfaceExtractionFilter" label="Interface Extraction">
      <Documentation short_help="The next level's domain of a partitioned mesh, and the completed part."
                     long_help="Splits a partitioned mesh into the interface mesh (next level) and the completed part.">
        The tets with at least one vertex shared by several parts (cell array partition, from
        Mesh Partition) form the next level's domain (section 2 and Figure 1 of Loseille,
        Menier, Alauzet, IMR 2015): output Interface, gathered on the first process. The
        other tets are completed: output Completed, left where they are. On both, the faces
        between the two sides carry triangles with ref -1 and the cell array constrained = 1:
        a remesher must not touch them. Points keep their global ids and tets their global
        cell ids, so that the pieces can be stitched. Vertices shared across processes are
        recognised through their global ids.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="cell" number_of_components="1"/>
        <Documentation>A tetrahedral mesh with a partition cell array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Partition" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="0;0;0;1;partition" default_values_delimiter=";">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The cell array of parts (non-negative integers).</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="GatherInterface" command="SetGatherInterface"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Gather the interface mesh on the first process.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Interface" index="0"/>
      <OutputPort name="Completed" index="1"/>
      <Hints>
        <ShowInMenu category="Mesh Adaptation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
