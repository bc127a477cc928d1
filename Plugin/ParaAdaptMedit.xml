<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MeditReader" class="vtkMeditReader" label="Medit Mesh Reader">
      <Documentation short_help="Reads Medit .mesh/.meshb files."
                     long_help="Reads a Medit mesh and the solution beside it.">
        Reads a Medit mesh (.mesh ASCII or .meshb binary, versions 1 to 4): vertices,
        triangles and tetrahedra with their references (cell array ref). A .sol or .solb
        file of the same stem is loaded as point data; its first field is named metric.
        The whole mesh is read on the first process.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName"
                            number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The Medit mesh file.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ReadSolution" command="SetReadSolution"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Load the .sol/.solb file of the same stem, if any.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="mesh meshb" file_description="Medit Mesh Files"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="writers">
    <WriterProxy name="MeditWriter" class="vtkMeditWriter" label="Medit Mesh Writer">
      <Documentation short_help="Writes Medit .mesh/.meshb files.">
        Writes tetrahedra and triangles with their references to a Medit mesh, and the
        metric point array to the .sol/.solb file of the same stem.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkUnstructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName"
                            number_of_elements="1">
        <Documentation>The file to write (.mesh or .meshb).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Metric" command="SetInputArrayToProcess"
                            number_of_elements="5" element_types="0 0 0 0 2"
                            default_values="0;0;0;0;metric" default_values_delimiter=";">
        <ArrayListDomain name="array_list" attribute_type="Tensors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The metric point array to write as the solution.</Documentation>
        <Hints>
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="WriteSolution" command="SetWriteSolution"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Write the metric to a .sol/.solb file of the same stem.</Documentation>
      </IntVectorProperty>
      <Hints>
        <WriterFactory extensions="mesh meshb" file_description="Medit Mesh Files"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
