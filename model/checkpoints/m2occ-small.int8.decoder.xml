<?xml version="1.0"?>
<net name="onnx_Frontend_IR" version="11">
	<layers>
		<layer id="0" name="feat_0" type="Parameter" version="opset1">
			<data shape="1,6,64,20,36" element_type="f32" />
			<output>
				<port id="0" precision="FP32" names="feat_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1" name="feat_1" type="Parameter" version="opset1">
			<data shape="1,6,64,10,18" element_type="f32" />
			<output>
				<port id="0" precision="FP32" names="feat_1">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="2" name="lidar2img" type="Parameter" version="opset1">
			<data shape="1,6,4,4" element_type="f32" />
			<output>
				<port id="0" precision="FP32" names="lidar2img">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="3" name="usable" type="Parameter" version="opset1">
			<data shape="1,6" element_type="boolean" />
			<output>
				<port id="0" precision="BOOL" names="usable">
					<dim>1</dim>
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="4" name="model.encoders.1.query" type="Const" version="opset1">
			<data element_type="f32" shape="1250, 96" offset="0" size="480000" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.query">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="5" name="/encoders.1/pos/pos.0/Constant" type="Const" version="opset1">
			<data element_type="f32" shape="1250, 3" offset="480000" size="15000" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/pos/pos.0/Constant_output_0">
					<dim>1250</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="6" name="model.encoders.1.pos.0.weight" type="Const" version="opset1">
			<data element_type="f32" shape="96, 3" offset="495000" size="1152" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.pos.0.weight">
					<dim>96</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="7" name="/encoders.1/pos/pos.0/Gemm/WithoutBiases" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1250</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="8" name="Constant_107873" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="9" name="Multiply_107876" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="10" name="Constant_107874" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="11" name="model.encoders.1.pos.0.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="496156" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.pos.0.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="12" name="Multiply_107877" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="13" name="/encoders.1/pos/pos.0/Gemm" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/pos/pos.0/Gemm_output_0">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="14" name="/encoders.1/pos/pos.1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/pos/pos.1/Relu_output_0">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="15" name="model.encoders.1.pos.2.weight" type="Const" version="opset1">
			<data element_type="f32" shape="96, 96" offset="496540" size="36864" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.pos.2.weight">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="16" name="/encoders.1/pos/pos.2/Gemm/WithoutBiases" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="17" name="Constant_107882" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="18" name="Multiply_107885" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="19" name="Constant_107883" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="20" name="model.encoders.1.pos.2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="533404" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.pos.2.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="21" name="Multiply_107886" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="22" name="/encoders.1/pos/pos.2/Gemm" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/pos/pos.2/Gemm_output_0">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="23" name="/encoders.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/Add_output_0">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="24" name="/encoders.1/Constant_12" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/Constant_12_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="25" name="/encoders.1/Unsqueeze_1" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/Unsqueeze_1_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="26" name="/encoders.1/Constant_13" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="533800" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/Constant_13_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="27" name="Constant_107895" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="28" name="/encoders.1/Constant_14" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/Constant_14_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="29" name="/encoders.1/ConstantOfShape" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/ConstantOfShape_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="30" name="/encoders.1/Constant_15" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/Constant_15_output_0" />
			</output>
		</layer>
		<layer id="31" name="/encoders.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/Mul_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="32" name="/encoders.1/Equal" type="Equal" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/Equal_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="33" name="/encoders.1/Where" type="Select" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64" names="/encoders.1/Where_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="34" name="/encoders.1/Expand" type="Broadcast" version="opset3">
			<data mode="bidirectional" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/Expand_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="35" name="model.encoders.1.layers.0.attn.out_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="533848" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.0.attn.out_proj.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="36" name="/encoders.1/layers.0/attn/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.1/layers.0/attn/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="37" name="/encoders.1/layers.0/attn/Constant_30" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_30_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="38" name="/encoders.1/layers.0/attn/Constant_31" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_31_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="39" name="Constant_108014" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="40" name="ShapeOf_108015" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="41" name="Broadcast_108016" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="42" name="/encoders.1/layers.0/attn/Constant_29" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_29_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="43" name="/encoders.1/layers.0/attn/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/encoders.1/layers.0/attn/Slice_output_0">
					<dim>0</dim>
				</port>
			</output>
		</layer>
		<layer id="44" name="/encoders.1/layers.0/attn/Constant_35" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_35_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="45" name="/encoders.1/layers.0/attn/Constant_33" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_33_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="46" name="/encoders.1/layers.0/attn/Constant_34" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534240" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_34_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="47" name="Constant_108024" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="48" name="ShapeOf_108025" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="49" name="Broadcast_108026" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="50" name="/encoders.1/layers.0/attn/Constant_32" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_32_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="51" name="/encoders.1/layers.0/attn/Slice_1" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/encoders.1/layers.0/attn/Slice_1_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="52" name="/encoders.1/layers.0/attn/Concat_1" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>0</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64" names="/encoders.1/layers.0/attn/Concat_1_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="53" name="/encoders.1/layers.0/attn/Reshape_6" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Reshape_6_output_0">
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="54" name="/encoders.1/layers.0/attn/Reshape_6/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="534248" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="55" name="/encoders.1/layers.0/attn/Reshape_6/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="534252" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="56" name="/encoders.1/layers.0/attn/Reshape_6/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="534248" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="57" name="/encoders.1/layers.0/attn/Reshape_6/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="534252" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="58" name="/encoders.1/layers.0/attn/Reshape_6/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="59" name="Constant_197597" type="Const" version="opset1">
			<data element_type="i8" shape="96, 64, 1, 1" offset="534256" size="6144" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="60" name="Convert_197598" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="61" name="Constant_197599" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="540400" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="62" name="/encoders.1/layers.0/attn/value_proj/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="63" name="/encoders.1/layers.0/attn/value_proj/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="0, 0" pads_end="0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>6</dim>
					<dim>96</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="64" name="model.encoders.1.layers.0.attn.value_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="540784" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.0.attn.value_proj.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="65" name="Constant_108039" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="66" name="ShapeOf_108045" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="67" name="ShapeOf_108037" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>96</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="68" name="ShapeOf_108038" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="69" name="Constant_108040" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="70" name="Subtract_108041" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="71" name="Broadcast_108042" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="72" name="Concat_108046" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="73" name="Reshape_108047" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="74" name="/encoders.1/layers.0/attn/value_proj/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>96</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/value_proj/Conv_output_0">
					<dim>6</dim>
					<dim>96</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="75" name="/encoders.1/layers.0/attn/Constant_36" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="541168" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_36_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="76" name="/encoders.1/layers.0/attn/Reshape_7" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>96</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Reshape_7_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="77" name="/encoders.1/layers.0/attn/Constant_38" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="541216" size="16" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_38_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="78" name="Constant_108055" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="79" name="/encoders.1/layers.0/attn/Constant_37" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="541232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_37_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="80" name="/encoders.1/layers.0/attn/ConstantOfShape_1" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/ConstantOfShape_1_output_0">
					<dim>10</dim>
				</port>
			</output>
		</layer>
		<layer id="81" name="/encoders.1/layers.0/attn/Concat_2" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>10</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/Concat_2_output_0">
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="82" name="/encoders.1/layers.0/attn/Constant_39" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="541240" size="16" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_39_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="83" name="/encoders.1/layers.0/attn/Reshape_8" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>12</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/Reshape_8_output_0">
					<dim>6</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="84" name="/encoders.1/layers.0/attn/Constant_41" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_41_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="85" name="/encoders.1/layers.0/attn/Constant_42" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="541256" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_42_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="86" name="/encoders.1/layers.0/attn/Constant_43" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_43_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="87" name="/encoders.1/layers.0/attn/Constant_40" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_40_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="88" name="/encoders.1/layers.0/attn/Slice_2" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>6</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/encoders.1/layers.0/attn/Slice_2_output_0">
					<dim>6</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="89" name="Constant_108065" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="541264" size="16" />
			<output>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="90" name="/encoders.1/layers.0/attn/Transpose_2" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="I64">
					<dim>6</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/Transpose_2_output_0">
					<dim>2</dim>
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="91" name="/encoders.1/layers.0/attn/Constant_44" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_44_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="92" name="/encoders.1/layers.0/attn/Reshape_9" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
					<dim>6</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/Reshape_9_output_0">
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="93" name="/encoders.1/layers.0/attn/Cast_4" type="Convert" version="opset1">
			<data destination_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>12</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.1/layers.0/attn/Cast_4_output_0">
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="94" name="Constant_108073" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="95" name="Split_108074" type="Split" version="opset1">
			<data num_splits="2" />
			<input>
				<port id="0" precision="I64">
					<dim>12</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>6</dim>
				</port>
				<port id="3" precision="I64">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="96" name="Constant_108072" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="97" name="/encoders.1/layers.0/attn/Pad" type="Pad" version="opset12">
			<data pad_mode="constant" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
				<port id="2" precision="I64">
					<dim>6</dim>
				</port>
				<port id="3" precision="FP32" />
			</input>
			<output>
				<port id="4" precision="FP32" names="/encoders.1/layers.0/attn/Pad_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>19</dim>
				</port>
			</output>
		</layer>
		<layer id="98" name="Constant_108081" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="541288" size="48" />
			<output>
				<port id="0" precision="I64">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="99" name="/encoders.1/layers.0/attn/Transpose_3" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>19</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Transpose_3_output_0">
					<dim>1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>6</dim>
					<dim>19</dim>
				</port>
			</output>
		</layer>
		<layer id="100" name="/encoders.1/layers.0/attn/Constant_45" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="541336" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_45_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="101" name="/encoders.1/layers.0/attn/Reshape_10" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>6</dim>
					<dim>19</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Reshape_10_output_0">
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>114</dim>
				</port>
			</output>
		</layer>
		<layer id="102" name="Constant_492" type="Const" version="opset1">
			<data element_type="f32" shape="1250, 4" offset="541368" size="20000" />
			<output>
				<port id="0" precision="FP32" names="onnx::Einsum_638">
					<dim>1250</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="103" name="/encoders.1/Einsum" type="Einsum" version="opset7">
			<data equation="bnij,qj->bnqi" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1250</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/Einsum_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="104" name="/encoders.0/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_1_output_0" />
			</output>
		</layer>
		<layer id="105" name="Constant_107834" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="106" name="/encoders.1/Gather" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/encoders.1/Gather_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="107" name="/encoders.1/Constant" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="561368" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/Constant_output_0" />
			</output>
		</layer>
		<layer id="108" name="/encoders.1/Greater" type="Greater" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/Greater_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="109" name="/encoders.1/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/Constant_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="110" name="/encoders.1/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/Constant_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="111" name="/encoders.1/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="112" name="/encoders.1/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/Constant_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="113" name="/encoders.1/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/encoders.1/Slice_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="114" name="Constant_107845" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="561372" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="115" name="/encoders.1/Constant_5" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="561368" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/Constant_5_output_0" />
			</output>
		</layer>
		<layer id="116" name="Maximum_107846" type="Maximum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="117" name="/encoders.1/Clip" type="Minimum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/Clip_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="118" name="/encoders.1/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/Constant_6_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="119" name="/encoders.1/Unsqueeze" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/Unsqueeze_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="120" name="/encoders.1/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/Div_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="121" name="/encoders.1/Constant_7" type="Const" version="opset1">
			<data element_type="f32" shape="2" offset="561376" size="8" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/Constant_7_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="122" name="/encoders.1/Div_1" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/Div_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="123" name="/encoders.0/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_output_0" />
			</output>
		</layer>
		<layer id="124" name="Constant_107853" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="125" name="/encoders.1/Gather_1" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/encoders.1/Gather_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="126" name="/encoders.1/Constant_8" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/Constant_8_output_0" />
			</output>
		</layer>
		<layer id="127" name="/encoders.1/Greater_1" type="Greater" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/Greater_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="128" name="/encoders.1/Constant_9" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/Constant_9_output_0" />
			</output>
		</layer>
		<layer id="129" name="/encoders.1/Less" type="Less" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/Less_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="130" name="/encoders.1/And" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/And_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="131" name="/encoders.0/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_3_output_0" />
			</output>
		</layer>
		<layer id="132" name="Constant_107860" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="133" name="/encoders.1/Gather_2" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/encoders.1/Gather_2_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="134" name="/encoders.1/Constant_10" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/Constant_10_output_0" />
			</output>
		</layer>
		<layer id="135" name="/encoders.1/Greater_2" type="Greater" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/Greater_2_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="136" name="/encoders.1/And_1" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/And_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="137" name="/encoders.1/Constant_11" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/Constant_11_output_0" />
			</output>
		</layer>
		<layer id="138" name="/encoders.1/Less_1" type="Less" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/Less_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="139" name="/encoders.1/And_2" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/And_2_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="140" name="/encoders.1/And_3" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/And_3_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="141" name="/Cast" type="Convert" version="opset1">
			<data destination_type="boolean" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="BOOL" names="/Cast_output_0">
					<dim>1</dim>
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="142" name="/encoders.0/Constant_15" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_15_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="143" name="/encoders.0/Unsqueeze_1" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/Unsqueeze_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="144" name="/encoders.1/And_4" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/And_4_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="145" name="/encoders.1/layers.0/attn/Cast" type="Convert" version="opset1">
			<data destination_type="i64" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.1/layers.0/attn/Cast_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="146" name="/encoders.1/layers.0/attn/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="561384" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_output_0" />
			</output>
		</layer>
		<layer id="147" name="/encoders.1/layers.0/attn/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/Mul_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="148" name="/encoders.1/layers.0/attn/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="1, 6, 1" offset="561392" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="149" name="/encoders.1/layers.0/attn/Sub" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/Sub_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="150" name="Constant_107913" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="151" name="/encoders.1/layers.0/attn/TopK" type="TopK" version="opset11">
			<data axis="1" mode="max" sort="value" index_element_type="i64" stable="false" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/TopK_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
				<port id="3" precision="I64" names="/encoders.1/layers.0/attn/TopK_output_1">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="152" name="/encoders.1/layers.0/attn/Constant_17" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="561440" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_17_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="153" name="/encoders.1/layers.0/attn/Reshape_3" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/Reshape_3_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="154" name="/encoders.1/layers.0/attn/Constant_19" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="561480" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_19_output_0" />
			</output>
		</layer>
		<layer id="155" name="/encoders.1/layers.0/attn/Mul_3" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/Mul_3_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="156" name="/encoders.1/layers.0/attn/Cast_3" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.0/attn/Cast_3_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="157" name="/encoders.1/layers.0/attn/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="158" name="/encoders.1/layers.0/attn/Unsqueeze" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/Unsqueeze_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="159" name="/encoders.1/layers.0/attn/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="561488" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_6_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="160" name="Constant_107921" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="161" name="/encoders.1/layers.0/attn/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="561520" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="162" name="/encoders.1/layers.0/attn/ConstantOfShape" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/ConstantOfShape_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="163" name="/encoders.1/layers.0/attn/Constant_5" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_5_output_0" />
			</output>
		</layer>
		<layer id="164" name="/encoders.1/layers.0/attn/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/Mul_1_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="165" name="/encoders.1/layers.0/attn/Equal" type="Equal" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/layers.0/attn/Equal_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="166" name="/encoders.1/layers.0/attn/Constant_7" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="561488" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_7_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="167" name="/encoders.1/layers.0/attn/Where" type="Select" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
				<port id="2" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64" names="/encoders.1/layers.0/attn/Where_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="168" name="/encoders.1/layers.0/attn/Expand" type="Broadcast" version="opset3">
			<data mode="bidirectional" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/attn/Expand_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="169" name="/encoders.1/layers.0/attn/GatherElements_1" type="GatherElements" version="opset6">
			<data axis="1" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/GatherElements_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="170" name="/encoders.1/layers.0/attn/Constant_11" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="561528" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_11_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="171" name="/encoders.1/layers.0/attn/Reshape_2" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Reshape_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="172" name="model.encoders.1.layers.0.attn.offsets.bias" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="561576" size="128" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.0.attn.offsets.bias">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="173" name="onnx::MatMul_1679" type="Const" version="opset1">
			<data element_type="f32" shape="96, 32" offset="561704" size="12288" />
			<output>
				<port id="0" precision="FP32" names="onnx::MatMul_1679">
					<dim>96</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="174" name="/encoders.1/layers.0/attn/offsets/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/offsets/MatMul_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="175" name="/encoders.1/layers.0/attn/offsets/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/offsets/Add_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="176" name="/encoders.1/layers.0/attn/Constant_9" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="573992" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_9_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="177" name="/encoders.1/layers.0/attn/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>32</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Reshape_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="178" name="/encoders.1/layers.0/attn/Constant_12" type="Const" version="opset1">
			<data element_type="f32" shape="2" offset="574040" size="8" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/attn/Constant_12_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="179" name="/encoders.1/layers.0/attn/Div_1" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Div_1_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="180" name="/encoders.1/layers.0/attn/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Add_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="181" name="Constant_107961" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="534240" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="182" name="/encoders.1/layers.0/attn/Gather" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/encoders.1/layers.0/attn/Gather_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="183" name="/encoders.1/layers.0/attn/Constant_13" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574048" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/attn/Constant_13_output_0" />
			</output>
		</layer>
		<layer id="184" name="/encoders.1/layers.0/attn/Mul_2" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Mul_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="185" name="/encoders.1/layers.0/attn/Constant_14" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574052" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/attn/Constant_14_output_0" />
			</output>
		</layer>
		<layer id="186" name="/encoders.1/layers.0/attn/Sub_1" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Sub_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="187" name="/encoders.1/layers.0/attn/Add_1" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Add_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="188" name="/encoders.1/layers.0/attn/Constant_20" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574052" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/attn/Constant_20_output_0" />
			</output>
		</layer>
		<layer id="189" name="/encoders.1/layers.0/attn/Add_2" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Add_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="190" name="Constant_107983" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="191" name="/encoders.1/layers.0/attn/Constant_21" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574056" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/attn/Constant_21_output_0" />
			</output>
		</layer>
		<layer id="192" name="/encoders.1/layers.0/attn/Reciprocal" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="true" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Reciprocal_output_0" />
			</output>
		</layer>
		<layer id="193" name="/encoders.1/layers.0/attn/Constant_22" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574060" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/attn/Constant_22_output_0" />
			</output>
		</layer>
		<layer id="194" name="/encoders.1/layers.0/attn/Mul_4" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Mul_4_output_0" />
			</output>
		</layer>
		<layer id="195" name="/encoders.1/layers.0/attn/Mul_5" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Mul_5_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="196" name="/encoders.1/layers.0/attn/Constant_23" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/attn/Constant_23_output_0" />
			</output>
		</layer>
		<layer id="197" name="/encoders.1/layers.0/attn/Sub_2" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Sub_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="198" name="/encoders.1/layers.0/attn/Constant_26" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_26_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="199" name="/encoders.1/layers.0/attn/Unsqueeze_1" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Unsqueeze_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="200" name="Constant_107990" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="534240" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="201" name="/encoders.1/layers.0/attn/Gather_1" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/encoders.1/layers.0/attn/Gather_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="202" name="/encoders.1/layers.0/attn/Constant_24" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574060" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/attn/Constant_24_output_0" />
			</output>
		</layer>
		<layer id="203" name="/encoders.1/layers.0/attn/Mul_6" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Mul_6_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="204" name="/encoders.1/layers.0/attn/Constant_25" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/attn/Constant_25_output_0" />
			</output>
		</layer>
		<layer id="205" name="/encoders.1/layers.0/attn/Sub_3" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Sub_3_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="206" name="/encoders.1/layers.0/attn/Constant_27" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_27_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="207" name="/encoders.1/layers.0/attn/Unsqueeze_2" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Unsqueeze_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="208" name="/encoders.1/layers.0/attn/Concat" type="Concat" version="opset1">
			<data axis="-1" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Concat_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="209" name="Constant_108001" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="574064" size="48" />
			<output>
				<port id="0" precision="I64">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="210" name="/encoders.1/layers.0/attn/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Transpose_output_0">
					<dim>1</dim>
					<dim>4</dim>
					<dim>1250</dim>
					<dim>2</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="211" name="/encoders.1/layers.0/attn/Constant_28" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="574112" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_28_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="212" name="/encoders.1/layers.0/attn/Reshape_4" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>4</dim>
					<dim>1250</dim>
					<dim>2</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Reshape_4_output_0">
					<dim>4</dim>
					<dim>1250</dim>
					<dim>8</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="213" name="/encoders.1/layers.0/attn/GridSample" type="GridSample" version="opset9">
			<data align_corners="false" mode="bilinear" padding_mode="zeros" />
			<input>
				<port id="0" precision="FP32">
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>114</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>4</dim>
					<dim>1250</dim>
					<dim>8</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/GridSample_output_0">
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="214" name="model.encoders.1.layers.0.attn.weights.bias" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="574144" size="64" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.0.attn.weights.bias">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="215" name="onnx::MatMul_1687" type="Const" version="opset1">
			<data element_type="f32" shape="96, 16" offset="574208" size="6144" />
			<output>
				<port id="0" precision="FP32" names="onnx::MatMul_1687">
					<dim>96</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="216" name="/encoders.1/layers.0/attn/weights/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/weights/MatMul_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="217" name="/encoders.1/layers.0/attn/weights/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/weights/Add_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="218" name="/encoders.1/layers.0/attn/Constant_10" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="580352" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_10_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="219" name="/encoders.1/layers.0/attn/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Reshape_1_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="220" name="/encoders.1/layers.0/attn/Softmax" type="SoftMax" version="opset8">
			<data axis="-1" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.0/attn/Softmax_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="221" name="/encoders.1/layers.0/attn/GatherElements" type="GatherElements" version="opset6">
			<data axis="1" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/layers.0/attn/GatherElements_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="222" name="/encoders.1/layers.0/attn/Cast_1" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.0/attn/Cast_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="223" name="Constant_107939" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="561372" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="224" name="/encoders.1/layers.0/attn/Constant_8" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/attn/Constant_8_output_0" />
			</output>
		</layer>
		<layer id="225" name="Constant_331" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::ReduceSum_316">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="226" name="/encoders.1/layers.0/attn/ReduceSum" type="ReduceSum" version="opset1">
			<data keep_dims="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/ReduceSum_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="227" name="Maximum_107940" type="Maximum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="228" name="/encoders.1/layers.0/attn/Clip" type="Minimum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Clip_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="229" name="/encoders.1/layers.0/attn/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Div_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="230" name="/encoders.1/layers.0/attn/Constant_18" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="561440" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_18_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="231" name="/encoders.1/layers.0/attn/Reshape_5" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Reshape_5_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="232" name="/encoders.1/layers.0/attn/Mul_7" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Mul_7_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="233" name="/encoders.1/layers.0/attn/Constant_15" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="580392" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/attn/Constant_15_output_0" />
			</output>
		</layer>
		<layer id="234" name="/encoders.1/layers.0/attn/Greater" type="Greater" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/layers.0/attn/Greater_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="235" name="/encoders.1/layers.0/attn/Constant_16" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574048" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/attn/Constant_16_output_0" />
			</output>
		</layer>
		<layer id="236" name="/encoders.1/layers.0/attn/Less" type="Less" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/layers.0/attn/Less_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="237" name="/encoders.1/layers.0/attn/And" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/layers.0/attn/And_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="238" name="/encoders.1/layers.0/attn/Cast_2" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.0/attn/Cast_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="239" name="/encoders.1/layers.0/attn/Mul_8" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Mul_8_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="240" name="Constant_108008" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="580400" size="40" />
			<output>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="241" name="/encoders.1/layers.0/attn/Transpose_1" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Transpose_1_output_0">
					<dim>1</dim>
					<dim>4</dim>
					<dim>1250</dim>
					<dim>2</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="242" name="/encoders.1/layers.0/attn/Constant_46" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="580440" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_46_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="243" name="/encoders.1/layers.0/attn/Reshape_11" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>4</dim>
					<dim>1250</dim>
					<dim>2</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Reshape_11_output_0">
					<dim>4</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="244" name="/encoders.1/layers.0/attn/Mul_9" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>4</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Mul_9_output_0">
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="245" name="Constant_432" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::ReduceSum_522">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="246" name="/encoders.1/layers.0/attn/ReduceSum_1" type="ReduceSum" version="opset1">
			<data keep_dims="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/ReduceSum_1_output_0">
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="247" name="/encoders.1/layers.0/attn/Constant_47" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="580472" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_47_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="248" name="/encoders.1/layers.0/attn/Reshape_12" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Reshape_12_output_0">
					<dim>1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="249" name="Constant_108093" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="580504" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="250" name="/encoders.1/layers.0/attn/Transpose_4" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Transpose_4_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="251" name="/encoders.1/layers.0/attn/Constant_48" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="580536" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_48_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="252" name="/encoders.1/layers.0/attn/Reshape_13" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Reshape_13_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="253" name="/encoders.1/layers.0/attn/Reshape_13/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="580560" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="254" name="/encoders.1/layers.0/attn/Reshape_13/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="580564" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="255" name="/encoders.1/layers.0/attn/Reshape_13/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="580560" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="256" name="/encoders.1/layers.0/attn/Reshape_13/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="580564" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="257" name="/encoders.1/layers.0/attn/Reshape_13/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="258" name="Constant_197601" type="Const" version="opset1">
			<data element_type="i8" shape="96, 96" offset="580568" size="9216" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="259" name="Convert_197602" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="260" name="Constant_197603" type="Const" version="opset1">
			<data element_type="f32" shape="1, 96" offset="589784" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="261" name="/encoders.1/layers.0/attn/out_proj/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="262" name="/encoders.1/layers.0/attn/out_proj/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/out_proj/MatMul_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="263" name="/encoders.1/layers.0/attn/out_proj/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/out_proj/Add_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="264" name="/encoders.1/layers.0/attn/Constant_49" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="590168" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/attn/Constant_49_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="265" name="/encoders.1/layers.0/attn/Reshape_14" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Reshape_14_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="266" name="/encoders.1/layers.0/attn/Constant_50" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/attn/Constant_50_output_0" />
			</output>
		</layer>
		<layer id="267" name="/encoders.1/layers.0/attn/Greater_1" type="Greater" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/layers.0/attn/Greater_1_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="268" name="/encoders.1/layers.0/attn/Cast_5" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.0/attn/Cast_5_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="269" name="/encoders.1/layers.0/attn/Mul_10" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/attn/Mul_10_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="270" name="/encoders.1/layers.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/Add_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="271" name="Constant_108112" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="272" name="Constant_108111" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="273" name="Constant_108110" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="274" name="Range_108113" type="Range" version="opset4">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="275" name="MVN_108114" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="276" name="model.encoders.1.layers.0.norm1.weight" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="590192" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.0.norm1.weight">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="277" name="Multiply_108122" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="278" name="model.encoders.1.layers.0.norm1.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="590576" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.0.norm1.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="279" name="/encoders.1/layers.0/norm1/LayerNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/norm1/LayerNormalization_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="280" name="model.encoders.1.layers.0.ffn.2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="590960" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="281" name="model.encoders.1.layers.0.ffn.0.bias" type="Const" version="opset1">
			<data element_type="f32" shape="192" offset="591344" size="768" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.0.ffn.0.bias">
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="282" name="/encoders.1/layers.0/ffn/ffn.0/MatMul/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="592112" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="283" name="/encoders.1/layers.0/ffn/ffn.0/MatMul/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="592116" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="284" name="/encoders.1/layers.0/ffn/ffn.0/MatMul/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="592112" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="285" name="/encoders.1/layers.0/ffn/ffn.0/MatMul/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="592116" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="286" name="/encoders.1/layers.0/ffn/ffn.0/MatMul/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="287" name="Constant_197605" type="Const" version="opset1">
			<data element_type="i8" shape="96, 192" offset="592120" size="18432" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="288" name="Convert_197606" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>192</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="289" name="Constant_197607" type="Const" version="opset1">
			<data element_type="f32" shape="1, 192" offset="610552" size="768" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="290" name="/encoders.1/layers.0/ffn/ffn.0/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>192</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>192</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="291" name="/encoders.1/layers.0/ffn/ffn.0/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>192</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/ffn/ffn.0/MatMul_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="292" name="/encoders.1/layers.0/ffn/ffn.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>192</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/ffn/ffn.0/Add_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="293" name="/encoders.1/layers.0/ffn/ffn.1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.0/ffn/ffn.1/Relu_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="294" name="/encoders.1/layers.0/ffn/ffn.1/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="295" name="/encoders.1/layers.0/ffn/ffn.1/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="611320" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="296" name="/encoders.1/layers.0/ffn/ffn.1/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="297" name="/encoders.1/layers.0/ffn/ffn.1/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="611320" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="298" name="/encoders.1/layers.0/ffn/ffn.1/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="299" name="Constant_197609" type="Const" version="opset1">
			<data element_type="i8" shape="192, 96" offset="611324" size="18432" />
			<output>
				<port id="0" precision="I8">
					<dim>192</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="300" name="Convert_197610" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>192</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>192</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="301" name="Constant_197611" type="Const" version="opset1">
			<data element_type="f32" shape="1, 96" offset="629756" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="302" name="/encoders.1/layers.0/ffn/ffn.2/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>192</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>192</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="303" name="/encoders.1/layers.0/ffn/ffn.2/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>192</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/ffn/ffn.2/MatMul_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="304" name="/encoders.1/layers.0/ffn/ffn.2/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/ffn/ffn.2/Add_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="305" name="/encoders.1/layers.0/Add_1" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/Add_1_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="306" name="Constant_108138" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="307" name="Constant_108137" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="308" name="Constant_108136" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="309" name="Range_108139" type="Range" version="opset4">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="310" name="MVN_108140" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="311" name="model.encoders.1.layers.0.norm2.weight" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="630140" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.0.norm2.weight">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="312" name="Multiply_108148" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="313" name="model.encoders.1.layers.0.norm2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="630524" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.0.norm2.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="314" name="/encoders.1/layers.0/norm2/LayerNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/norm2/LayerNormalization_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="315" name="Constant_108150" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="630912" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="316" name="/encoders.1/layers.0/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/Transpose_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="317" name="/encoders.1/layers.0/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="630936" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/Constant_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="318" name="/encoders.1/layers.0/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/Reshape_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="319" name="/encoders.1/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="630976" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="320" name="/encoders.1/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="630980" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="321" name="/encoders.1/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="630976" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="322" name="/encoders.1/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="630980" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="323" name="/encoders.1/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="324" name="Constant_197613" type="Const" version="opset1">
			<data element_type="i8" shape="96, 96, 3, 3, 3" offset="630984" size="248832" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="325" name="Convert_197614" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="326" name="Constant_197615" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1, 1" offset="879816" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="327" name="/encoders.1/layers.0/conv/conv.0/conv.0.0/Conv/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="328" name="/encoders.1/layers.0/conv/conv.0/conv.0.0/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/conv/conv.0/conv.0.0/Conv_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="329" name="/encoders.1/layers.0/conv/conv.0/conv.0.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/conv/conv.0/conv.0.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="330" name="/encoders.1/layers.0/conv/conv.0/conv.0.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/conv/conv.0/conv.0.1/Reshape_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="331" name="Constant_108161" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="332" name="MVN_108162" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="333" name="/encoders.1/layers.0/conv/conv.0/conv.0.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/conv/conv.0/conv.0.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="334" name="Constant_108165" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="335" name="ShapeOf_108171" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="336" name="ShapeOf_108163" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="337" name="ShapeOf_108164" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="338" name="Constant_108166" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="339" name="Subtract_108167" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="340" name="Broadcast_108168" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="341" name="Concat_108172" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="342" name="Reshape_108173" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="343" name="Multiply_108174" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="344" name="/encoders.1/layers.0/conv/conv.0/conv.0.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/conv/conv.0/conv.0.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="345" name="Constant_108175" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="346" name="ShapeOf_108181" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="347" name="Constant_108176" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="348" name="Subtract_108177" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="349" name="Broadcast_108178" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="350" name="Concat_108182" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="351" name="Reshape_108183" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="352" name="/encoders.1/layers.0/conv/conv.0/conv.0.1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/conv/conv.0/conv.0.1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="353" name="/encoders.1/layers.0/conv/conv.0/conv.0.1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.1/layers.0/conv/conv.0/conv.0.1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="354" name="/encoders.1/layers.0/conv/conv.0/conv.0.1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/conv/conv.0/conv.0.1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="355" name="onnx::Mul_1775" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="880352" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1775">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="356" name="/encoders.1/layers.0/conv/conv.0/conv.0.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/conv/conv.0/conv.0.1/Mul_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="357" name="onnx::Add_1776" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="880736" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1776">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="358" name="/encoders.1/layers.0/conv/conv.0/conv.0.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/conv/conv.0/conv.0.1/Add_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="359" name="/encoders.1/layers.0/conv/conv.0/conv.0.2/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.0/conv/conv.0/conv.0.2/Relu_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="360" name="/encoders.1/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="361" name="/encoders.1/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="881120" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="362" name="/encoders.1/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="363" name="/encoders.1/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="881120" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="364" name="/encoders.1/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="365" name="Constant_197617" type="Const" version="opset1">
			<data element_type="i8" shape="96, 96, 3, 3, 3" offset="881124" size="248832" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="366" name="Convert_197618" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="367" name="Constant_197619" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1, 1" offset="1129956" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="368" name="/encoders.1/layers.0/conv/conv.1/conv.1.0/Conv/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="369" name="/encoders.1/layers.0/conv/conv.1/conv.1.0/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/conv/conv.1/conv.1.0/Conv_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="370" name="/encoders.1/layers.0/conv/conv.1/conv.1.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/conv/conv.1/conv.1.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="371" name="/encoders.1/layers.0/conv/conv.1/conv.1.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/conv/conv.1/conv.1.1/Reshape_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="372" name="Constant_108199" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="373" name="MVN_108200" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="374" name="/encoders.1/layers.0/conv/conv.1/conv.1.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/conv/conv.1/conv.1.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="375" name="Constant_108203" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="376" name="ShapeOf_108209" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="377" name="ShapeOf_108201" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="378" name="ShapeOf_108202" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="379" name="Constant_108204" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="380" name="Subtract_108205" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="381" name="Broadcast_108206" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="382" name="Concat_108210" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="383" name="Reshape_108211" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="384" name="Multiply_108212" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="385" name="/encoders.1/layers.0/conv/conv.1/conv.1.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.0/conv/conv.1/conv.1.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="386" name="Constant_108213" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="387" name="ShapeOf_108219" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="388" name="Constant_108214" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="389" name="Subtract_108215" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="390" name="Broadcast_108216" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="391" name="Concat_108220" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="392" name="Reshape_108221" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="393" name="/encoders.1/layers.0/conv/conv.1/conv.1.1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/conv/conv.1/conv.1.1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="394" name="/encoders.1/layers.0/conv/conv.1/conv.1.1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.1/layers.0/conv/conv.1/conv.1.1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="395" name="/encoders.1/layers.0/conv/conv.1/conv.1.1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/conv/conv.1/conv.1.1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="396" name="onnx::Mul_1777" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="1130340" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1777">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="397" name="/encoders.1/layers.0/conv/conv.1/conv.1.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/conv/conv.1/conv.1.1/Mul_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="398" name="onnx::Add_1778" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="1130724" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1778">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="399" name="/encoders.1/layers.0/conv/conv.1/conv.1.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/conv/conv.1/conv.1.1/Add_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="400" name="/encoders.1/layers.0/conv/conv.1/conv.1.2/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.0/conv/conv.1/conv.1.2/Relu_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="401" name="/encoders.1/layers.0/Add_2" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/Add_2_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="402" name="/encoders.1/layers.0/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.1/layers.0/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="403" name="/encoders.1/layers.0/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/Constant_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="404" name="/encoders.1/layers.0/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/Constant_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="405" name="Constant_108235" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="406" name="ShapeOf_108236" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="407" name="Broadcast_108237" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="408" name="/encoders.1/layers.0/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/Constant_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="409" name="/encoders.1/layers.0/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/encoders.1/layers.0/Slice_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="410" name="/encoders.1/layers.0/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.0/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="411" name="/encoders.1/layers.0/Concat" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.0/Concat_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="412" name="/encoders.1/layers.0/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/Reshape_1_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="413" name="Constant_108245" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="630912" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="414" name="/encoders.1/layers.0/Transpose_1" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.0/Transpose_1_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="415" name="model.encoders.1.layers.1.attn.out_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="1131108" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.1.attn.out_proj.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="416" name="Constant_197621" type="Const" version="opset1">
			<data element_type="i8" shape="96, 64, 1, 1" offset="1131492" size="6144" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="417" name="Convert_197622" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="418" name="Constant_197623" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="1137636" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="419" name="/encoders.1/layers.1/attn/value_proj/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="420" name="/encoders.1/layers.1/attn/value_proj/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="0, 0" pads_end="0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>6</dim>
					<dim>96</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="421" name="model.encoders.1.layers.1.attn.value_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="1138020" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.1.attn.value_proj.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="422" name="Constant_108314" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="423" name="ShapeOf_108320" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="424" name="ShapeOf_108312" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>96</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="425" name="ShapeOf_108313" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="426" name="Constant_108315" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="427" name="Subtract_108316" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="428" name="Broadcast_108317" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="429" name="Concat_108321" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="430" name="Reshape_108322" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="431" name="/encoders.1/layers.1/attn/value_proj/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>96</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/value_proj/Conv_output_0">
					<dim>6</dim>
					<dim>96</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="432" name="/encoders.1/layers.1/attn/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="541168" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="433" name="/encoders.1/layers.1/attn/Reshape_6" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>96</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Reshape_6_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="434" name="/encoders.1/layers.1/attn/Constant_21" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="541216" size="16" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_21_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="435" name="Constant_108328" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="436" name="/encoders.1/layers.1/attn/Constant_20" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="541232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_20_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="437" name="/encoders.1/layers.1/attn/ConstantOfShape" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.1/attn/ConstantOfShape_output_0">
					<dim>10</dim>
				</port>
			</output>
		</layer>
		<layer id="438" name="/encoders.1/layers.1/attn/Concat_1" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>10</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.1/attn/Concat_1_output_0">
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="439" name="/encoders.1/layers.1/attn/Constant_22" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="541240" size="16" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_22_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="440" name="/encoders.1/layers.1/attn/Reshape_7" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>12</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.1/attn/Reshape_7_output_0">
					<dim>6</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="441" name="/encoders.1/layers.1/attn/Constant_24" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_24_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="442" name="/encoders.1/layers.1/attn/Constant_25" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="541256" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_25_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="443" name="/encoders.1/layers.1/attn/Constant_26" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_26_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="444" name="/encoders.1/layers.1/attn/Constant_23" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_23_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="445" name="/encoders.1/layers.1/attn/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>6</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/encoders.1/layers.1/attn/Slice_output_0">
					<dim>6</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="446" name="Constant_108338" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="541264" size="16" />
			<output>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="447" name="/encoders.1/layers.1/attn/Transpose_2" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="I64">
					<dim>6</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.1/attn/Transpose_2_output_0">
					<dim>2</dim>
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="448" name="/encoders.1/layers.1/attn/Constant_27" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_27_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="449" name="/encoders.1/layers.1/attn/Reshape_8" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
					<dim>6</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.1/attn/Reshape_8_output_0">
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="450" name="/encoders.1/layers.1/attn/Cast_2" type="Convert" version="opset1">
			<data destination_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>12</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.1/layers.1/attn/Cast_2_output_0">
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="451" name="Constant_108346" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="452" name="Split_108347" type="Split" version="opset1">
			<data num_splits="2" />
			<input>
				<port id="0" precision="I64">
					<dim>12</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>6</dim>
				</port>
				<port id="3" precision="I64">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="453" name="Constant_108345" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="454" name="/encoders.1/layers.1/attn/Pad" type="Pad" version="opset12">
			<data pad_mode="constant" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
				<port id="2" precision="I64">
					<dim>6</dim>
				</port>
				<port id="3" precision="FP32" />
			</input>
			<output>
				<port id="4" precision="FP32" names="/encoders.1/layers.1/attn/Pad_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>19</dim>
				</port>
			</output>
		</layer>
		<layer id="455" name="Constant_108354" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="541288" size="48" />
			<output>
				<port id="0" precision="I64">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="456" name="/encoders.1/layers.1/attn/Transpose_3" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>19</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Transpose_3_output_0">
					<dim>1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>6</dim>
					<dim>19</dim>
				</port>
			</output>
		</layer>
		<layer id="457" name="/encoders.1/layers.1/attn/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="541336" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_1_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="458" name="/encoders.1/layers.1/attn/Reshape_9" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>6</dim>
					<dim>19</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Reshape_9_output_0">
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>114</dim>
				</port>
			</output>
		</layer>
		<layer id="459" name="/encoders.1/layers.1/attn/Constant_10" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="561440" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_10_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="460" name="/encoders.1/layers.1/attn/Reshape_3" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.1/attn/Reshape_3_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="461" name="/encoders.1/layers.1/attn/Constant_12" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="561480" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_12_output_0" />
			</output>
		</layer>
		<layer id="462" name="/encoders.1/layers.1/attn/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.1/attn/Mul_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="463" name="/encoders.1/layers.1/attn/Cast_1" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.1/attn/Cast_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="464" name="/encoders.1/layers.1/attn/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="561528" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_4_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="465" name="/encoders.1/layers.1/attn/Reshape_2" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Reshape_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="466" name="model.encoders.1.layers.1.attn.offsets.bias" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="1138404" size="128" />
			<output>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="467" name="/encoders.1/layers.1/attn/offsets/MatMul/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1138532" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="468" name="/encoders.1/layers.1/attn/offsets/MatMul/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1138536" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="469" name="/encoders.1/layers.1/attn/offsets/MatMul/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1138532" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="470" name="/encoders.1/layers.1/attn/offsets/MatMul/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1138536" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="471" name="/encoders.1/layers.1/attn/offsets/MatMul/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="472" name="Constant_197625" type="Const" version="opset1">
			<data element_type="i8" shape="96, 32" offset="1138540" size="3072" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="473" name="Convert_197626" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="474" name="Constant_197627" type="Const" version="opset1">
			<data element_type="f32" shape="1, 32" offset="1141612" size="128" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="475" name="/encoders.1/layers.1/attn/offsets/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>32</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="476" name="/encoders.1/layers.1/attn/offsets/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/offsets/MatMul_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="477" name="/encoders.1/layers.1/attn/offsets/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/offsets/Add_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="478" name="/encoders.1/layers.1/attn/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="573992" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_2_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="479" name="/encoders.1/layers.1/attn/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>32</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Reshape_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="480" name="/encoders.1/layers.1/attn/Constant_5" type="Const" version="opset1">
			<data element_type="f32" shape="2" offset="574040" size="8" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/attn/Constant_5_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="481" name="/encoders.1/layers.1/attn/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Div_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="482" name="/encoders.1/layers.1/attn/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Add_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="483" name="Constant_108265" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="534240" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="484" name="/encoders.1/layers.1/attn/Gather" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/encoders.1/layers.1/attn/Gather_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="485" name="/encoders.1/layers.1/attn/Constant_6" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574048" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/attn/Constant_6_output_0" />
			</output>
		</layer>
		<layer id="486" name="/encoders.1/layers.1/attn/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Mul_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="487" name="/encoders.1/layers.1/attn/Constant_7" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574052" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/attn/Constant_7_output_0" />
			</output>
		</layer>
		<layer id="488" name="/encoders.1/layers.1/attn/Sub" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Sub_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="489" name="/encoders.1/layers.1/attn/Add_1" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Add_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="490" name="/encoders.1/layers.1/attn/Constant_13" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574052" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/attn/Constant_13_output_0" />
			</output>
		</layer>
		<layer id="491" name="/encoders.1/layers.1/attn/Add_2" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Add_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="492" name="/encoders.1/layers.1/attn/Mul_2" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Mul_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="493" name="/encoders.1/layers.1/attn/Constant_14" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/attn/Constant_14_output_0" />
			</output>
		</layer>
		<layer id="494" name="/encoders.1/layers.1/attn/Sub_1" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Sub_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="495" name="/encoders.1/layers.1/attn/Constant_17" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_17_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="496" name="/encoders.1/layers.1/attn/Unsqueeze" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Unsqueeze_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="497" name="Constant_108289" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="534240" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="498" name="/encoders.1/layers.1/attn/Gather_1" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/encoders.1/layers.1/attn/Gather_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="499" name="/encoders.1/layers.1/attn/Constant_15" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574060" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/attn/Constant_15_output_0" />
			</output>
		</layer>
		<layer id="500" name="/encoders.1/layers.1/attn/Mul_3" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Mul_3_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="501" name="/encoders.1/layers.1/attn/Constant_16" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/attn/Constant_16_output_0" />
			</output>
		</layer>
		<layer id="502" name="/encoders.1/layers.1/attn/Sub_2" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Sub_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="503" name="/encoders.1/layers.1/attn/Constant_18" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_18_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="504" name="/encoders.1/layers.1/attn/Unsqueeze_1" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Unsqueeze_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="505" name="/encoders.1/layers.1/attn/Concat" type="Concat" version="opset1">
			<data axis="-1" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Concat_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="506" name="Constant_108300" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="574064" size="48" />
			<output>
				<port id="0" precision="I64">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="507" name="/encoders.1/layers.1/attn/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Transpose_output_0">
					<dim>1</dim>
					<dim>4</dim>
					<dim>1250</dim>
					<dim>2</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="508" name="/encoders.1/layers.1/attn/Constant_19" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="574112" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_19_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="509" name="/encoders.1/layers.1/attn/Reshape_4" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>4</dim>
					<dim>1250</dim>
					<dim>2</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Reshape_4_output_0">
					<dim>4</dim>
					<dim>1250</dim>
					<dim>8</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="510" name="/encoders.1/layers.1/attn/GridSample" type="GridSample" version="opset9">
			<data align_corners="false" mode="bilinear" padding_mode="zeros" />
			<input>
				<port id="0" precision="FP32">
					<dim>4</dim>
					<dim>24</dim>
					<dim>10</dim>
					<dim>114</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>4</dim>
					<dim>1250</dim>
					<dim>8</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/GridSample_output_0">
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="511" name="model.encoders.1.layers.1.attn.weights.bias" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="1141740" size="64" />
			<output>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="512" name="/encoders.1/layers.1/attn/weights/MatMul/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1138532" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="513" name="/encoders.1/layers.1/attn/weights/MatMul/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1138536" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="514" name="/encoders.1/layers.1/attn/weights/MatMul/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1138532" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="515" name="/encoders.1/layers.1/attn/weights/MatMul/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1138536" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="516" name="/encoders.1/layers.1/attn/weights/MatMul/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="517" name="Constant_197629" type="Const" version="opset1">
			<data element_type="i8" shape="96, 16" offset="1141804" size="1536" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="518" name="Convert_197630" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="519" name="Constant_197631" type="Const" version="opset1">
			<data element_type="f32" shape="1, 16" offset="1143340" size="64" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="520" name="/encoders.1/layers.1/attn/weights/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="521" name="/encoders.1/layers.1/attn/weights/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/weights/MatMul_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="522" name="/encoders.1/layers.1/attn/weights/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/weights/Add_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="523" name="/encoders.1/layers.1/attn/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="580352" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_3_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="524" name="/encoders.1/layers.1/attn/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Reshape_1_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="525" name="/encoders.1/layers.1/attn/Softmax" type="SoftMax" version="opset8">
			<data axis="-1" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.1/attn/Softmax_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="526" name="/encoders.1/layers.1/attn/Constant_11" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="561440" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_11_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="527" name="/encoders.1/layers.1/attn/Reshape_5" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Reshape_5_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="528" name="/encoders.1/layers.1/attn/Mul_4" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Mul_4_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="529" name="/encoders.1/layers.1/attn/Constant_8" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="580392" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/attn/Constant_8_output_0" />
			</output>
		</layer>
		<layer id="530" name="/encoders.1/layers.1/attn/Greater" type="Greater" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/layers.1/attn/Greater_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="531" name="/encoders.1/layers.1/attn/Constant_9" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574048" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/attn/Constant_9_output_0" />
			</output>
		</layer>
		<layer id="532" name="/encoders.1/layers.1/attn/Less" type="Less" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/layers.1/attn/Less_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="533" name="/encoders.1/layers.1/attn/And" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/layers.1/attn/And_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="534" name="/encoders.1/layers.1/attn/Cast" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.1/attn/Cast_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="535" name="/encoders.1/layers.1/attn/Mul_5" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Mul_5_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="536" name="Constant_108307" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="580400" size="40" />
			<output>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="537" name="/encoders.1/layers.1/attn/Transpose_1" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Transpose_1_output_0">
					<dim>1</dim>
					<dim>4</dim>
					<dim>1250</dim>
					<dim>2</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="538" name="/encoders.1/layers.1/attn/Constant_28" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="580440" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_28_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="539" name="/encoders.1/layers.1/attn/Reshape_10" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>4</dim>
					<dim>1250</dim>
					<dim>2</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Reshape_10_output_0">
					<dim>4</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="540" name="/encoders.1/layers.1/attn/Mul_6" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>4</dim>
					<dim>1</dim>
					<dim>1250</dim>
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Mul_6_output_0">
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="541" name="/encoders.1/layers.1/attn/ReduceSum" type="ReduceSum" version="opset1">
			<data keep_dims="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/ReduceSum_output_0">
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="542" name="/encoders.1/layers.1/attn/Constant_29" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="580472" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_29_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="543" name="/encoders.1/layers.1/attn/Reshape_11" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Reshape_11_output_0">
					<dim>1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="544" name="Constant_108364" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="580504" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="545" name="/encoders.1/layers.1/attn/Transpose_4" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Transpose_4_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="546" name="/encoders.1/layers.1/attn/Constant_30" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="580536" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_30_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="547" name="/encoders.1/layers.1/attn/Reshape_12" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>4</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Reshape_12_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="548" name="/encoders.1/layers.1/attn/Reshape_12/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1143404" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="549" name="/encoders.1/layers.1/attn/Reshape_12/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1143408" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="550" name="/encoders.1/layers.1/attn/Reshape_12/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1143404" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="551" name="/encoders.1/layers.1/attn/Reshape_12/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1143408" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="552" name="/encoders.1/layers.1/attn/Reshape_12/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="553" name="Constant_197633" type="Const" version="opset1">
			<data element_type="i8" shape="96, 96" offset="1143412" size="9216" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="554" name="Convert_197634" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="555" name="Constant_197635" type="Const" version="opset1">
			<data element_type="f32" shape="1, 96" offset="1152628" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="556" name="/encoders.1/layers.1/attn/out_proj/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="557" name="/encoders.1/layers.1/attn/out_proj/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/out_proj/MatMul_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="558" name="/encoders.1/layers.1/attn/out_proj/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/out_proj/Add_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="559" name="/encoders.1/layers.1/attn/Constant_31" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="590168" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/attn/Constant_31_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="560" name="/encoders.1/layers.1/attn/Reshape_13" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Reshape_13_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="561" name="/encoders.1/layers.1/attn/Constant_32" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/attn/Constant_32_output_0" />
			</output>
		</layer>
		<layer id="562" name="/encoders.1/layers.1/attn/Greater_1" type="Greater" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.1/layers.1/attn/Greater_1_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="563" name="/encoders.1/layers.1/attn/Cast_3" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.1/attn/Cast_3_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="564" name="/encoders.1/layers.1/attn/Mul_7" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/attn/Mul_7_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="565" name="/encoders.1/layers.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/Add_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="566" name="Constant_108383" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="567" name="Constant_108382" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="568" name="Constant_108381" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="569" name="Range_108384" type="Range" version="opset4">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="570" name="MVN_108385" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="571" name="model.encoders.1.layers.1.norm1.weight" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="1153012" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.1.norm1.weight">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="572" name="Multiply_108393" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="573" name="model.encoders.1.layers.1.norm1.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="1153396" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.1.norm1.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="574" name="/encoders.1/layers.1/norm1/LayerNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/norm1/LayerNormalization_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="575" name="model.encoders.1.layers.1.ffn.2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="1153780" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="576" name="model.encoders.1.layers.1.ffn.0.bias" type="Const" version="opset1">
			<data element_type="f32" shape="192" offset="1154164" size="768" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.1.ffn.0.bias">
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="577" name="/encoders.1/layers.1/ffn/ffn.0/MatMul/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1154932" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="578" name="/encoders.1/layers.1/ffn/ffn.0/MatMul/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1154936" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="579" name="/encoders.1/layers.1/ffn/ffn.0/MatMul/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1154932" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="580" name="/encoders.1/layers.1/ffn/ffn.0/MatMul/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1154936" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="581" name="/encoders.1/layers.1/ffn/ffn.0/MatMul/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="582" name="Constant_197637" type="Const" version="opset1">
			<data element_type="i8" shape="96, 192" offset="1154940" size="18432" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="583" name="Convert_197638" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>192</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="584" name="Constant_197639" type="Const" version="opset1">
			<data element_type="f32" shape="1, 192" offset="1173372" size="768" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="585" name="/encoders.1/layers.1/ffn/ffn.0/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>192</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>192</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="586" name="/encoders.1/layers.1/ffn/ffn.0/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>192</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/ffn/ffn.0/MatMul_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="587" name="/encoders.1/layers.1/ffn/ffn.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>192</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/ffn/ffn.0/Add_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="588" name="/encoders.1/layers.1/ffn/ffn.1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.1/ffn/ffn.1/Relu_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="589" name="/encoders.1/layers.1/ffn/ffn.1/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="590" name="/encoders.1/layers.1/ffn/ffn.1/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1174140" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="591" name="/encoders.1/layers.1/ffn/ffn.1/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="592" name="/encoders.1/layers.1/ffn/ffn.1/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1174140" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="593" name="/encoders.1/layers.1/ffn/ffn.1/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="594" name="Constant_197641" type="Const" version="opset1">
			<data element_type="i8" shape="192, 96" offset="1174144" size="18432" />
			<output>
				<port id="0" precision="I8">
					<dim>192</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="595" name="Convert_197642" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>192</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>192</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="596" name="Constant_197643" type="Const" version="opset1">
			<data element_type="f32" shape="1, 96" offset="1192576" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="597" name="/encoders.1/layers.1/ffn/ffn.2/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>192</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>192</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="598" name="/encoders.1/layers.1/ffn/ffn.2/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>192</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>192</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/ffn/ffn.2/MatMul_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="599" name="/encoders.1/layers.1/ffn/ffn.2/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/ffn/ffn.2/Add_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="600" name="/encoders.1/layers.1/Add_1" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/Add_1_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="601" name="Constant_108409" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="602" name="Constant_108408" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="603" name="Constant_108407" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="604" name="Range_108410" type="Range" version="opset4">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="605" name="MVN_108411" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="606" name="model.encoders.1.layers.1.norm2.weight" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="1192960" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.1.norm2.weight">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="607" name="Multiply_108419" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="608" name="model.encoders.1.layers.1.norm2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="1193344" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.1.layers.1.norm2.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="609" name="/encoders.1/layers.1/norm2/LayerNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/norm2/LayerNormalization_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="610" name="Constant_108421" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="630912" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="611" name="/encoders.1/layers.1/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/Transpose_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="612" name="/encoders.1/layers.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="630936" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/Constant_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="613" name="/encoders.1/layers.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/Reshape_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="614" name="/encoders.1/layers.1/conv/conv.0/conv.0.0/Conv/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1193728" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="615" name="/encoders.1/layers.1/conv/conv.0/conv.0.0/Conv/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1193732" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="616" name="/encoders.1/layers.1/conv/conv.0/conv.0.0/Conv/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1193728" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="617" name="/encoders.1/layers.1/conv/conv.0/conv.0.0/Conv/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1193732" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="618" name="/encoders.1/layers.1/conv/conv.0/conv.0.0/Conv/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="619" name="Constant_197645" type="Const" version="opset1">
			<data element_type="i8" shape="96, 96, 3, 3, 3" offset="1193736" size="248832" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="620" name="Convert_197646" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="621" name="Constant_197647" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1, 1" offset="1442568" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="622" name="/encoders.1/layers.1/conv/conv.0/conv.0.0/Conv/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="623" name="/encoders.1/layers.1/conv/conv.0/conv.0.0/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/conv/conv.0/conv.0.0/Conv_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="624" name="/encoders.1/layers.1/conv/conv.0/conv.0.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/conv/conv.0/conv.0.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="625" name="/encoders.1/layers.1/conv/conv.0/conv.0.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/conv/conv.0/conv.0.1/Reshape_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="626" name="Constant_108432" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="627" name="MVN_108433" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="628" name="/encoders.1/layers.1/conv/conv.0/conv.0.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/conv/conv.0/conv.0.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="629" name="Constant_108436" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="630" name="ShapeOf_108442" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="631" name="ShapeOf_108434" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="632" name="ShapeOf_108435" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="633" name="Constant_108437" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="634" name="Subtract_108438" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="635" name="Broadcast_108439" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="636" name="Concat_108443" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="637" name="Reshape_108444" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="638" name="Multiply_108445" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="639" name="/encoders.1/layers.1/conv/conv.0/conv.0.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/conv/conv.0/conv.0.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="640" name="Constant_108446" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="641" name="ShapeOf_108452" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="642" name="Constant_108447" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="643" name="Subtract_108448" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="644" name="Broadcast_108449" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="645" name="Concat_108453" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="646" name="Reshape_108454" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="647" name="/encoders.1/layers.1/conv/conv.0/conv.0.1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/conv/conv.0/conv.0.1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="648" name="/encoders.1/layers.1/conv/conv.0/conv.0.1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.1/layers.1/conv/conv.0/conv.0.1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="649" name="/encoders.1/layers.1/conv/conv.0/conv.0.1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/conv/conv.0/conv.0.1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="650" name="onnx::Mul_1850" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="1442952" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1850">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="651" name="/encoders.1/layers.1/conv/conv.0/conv.0.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/conv/conv.0/conv.0.1/Mul_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="652" name="onnx::Add_1851" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="1443336" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1851">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="653" name="/encoders.1/layers.1/conv/conv.0/conv.0.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/conv/conv.0/conv.0.1/Add_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="654" name="/encoders.1/layers.1/conv/conv.0/conv.0.2/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.1/conv/conv.0/conv.0.2/Relu_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="655" name="/encoders.1/layers.1/conv/conv.0/conv.0.2/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="656" name="/encoders.1/layers.1/conv/conv.0/conv.0.2/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1443720" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="657" name="/encoders.1/layers.1/conv/conv.0/conv.0.2/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="658" name="/encoders.1/layers.1/conv/conv.0/conv.0.2/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1443720" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="659" name="/encoders.1/layers.1/conv/conv.0/conv.0.2/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="660" name="Constant_197649" type="Const" version="opset1">
			<data element_type="i8" shape="96, 96, 3, 3, 3" offset="1443724" size="248832" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="661" name="Convert_197650" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="662" name="Constant_197651" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1, 1" offset="1692556" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="663" name="/encoders.1/layers.1/conv/conv.1/conv.1.0/Conv/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="664" name="/encoders.1/layers.1/conv/conv.1/conv.1.0/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/conv/conv.1/conv.1.0/Conv_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="665" name="/encoders.1/layers.1/conv/conv.1/conv.1.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/conv/conv.1/conv.1.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="666" name="/encoders.1/layers.1/conv/conv.1/conv.1.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/conv/conv.1/conv.1.1/Reshape_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="667" name="Constant_108470" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="668" name="MVN_108471" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="669" name="/encoders.1/layers.1/conv/conv.1/conv.1.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/conv/conv.1/conv.1.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="670" name="Constant_108474" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="671" name="ShapeOf_108480" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="672" name="ShapeOf_108472" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="673" name="ShapeOf_108473" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="674" name="Constant_108475" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="675" name="Subtract_108476" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="676" name="Broadcast_108477" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="677" name="Concat_108481" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="678" name="Reshape_108482" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="679" name="Multiply_108483" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="680" name="/encoders.1/layers.1/conv/conv.1/conv.1.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.1/layers.1/conv/conv.1/conv.1.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="681" name="Constant_108484" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="682" name="ShapeOf_108490" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="683" name="Constant_108485" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="684" name="Subtract_108486" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="685" name="Broadcast_108487" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="686" name="Concat_108491" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="687" name="Reshape_108492" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="688" name="/encoders.1/layers.1/conv/conv.1/conv.1.1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/conv/conv.1/conv.1.1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
			</output>
		</layer>
		<layer id="689" name="/encoders.1/layers.1/conv/conv.1/conv.1.1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.1/layers.1/conv/conv.1/conv.1.1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="690" name="/encoders.1/layers.1/conv/conv.1/conv.1.1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>7500</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/conv/conv.1/conv.1.1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="691" name="onnx::Mul_1852" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="1692940" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1852">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="692" name="/encoders.1/layers.1/conv/conv.1/conv.1.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/conv/conv.1/conv.1.1/Mul_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="693" name="onnx::Add_1853" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="1693324" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1853">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="694" name="/encoders.1/layers.1/conv/conv.1/conv.1.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/conv/conv.1/conv.1.1/Add_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="695" name="/encoders.1/layers.1/conv/conv.1/conv.1.2/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.1/layers.1/conv/conv.1/conv.1.2/Relu_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="696" name="/encoders.1/layers.1/Add_2" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/Add_2_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="697" name="/encoders.1/layers.1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.1/layers.1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="698" name="/encoders.1/layers.1/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/Constant_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="699" name="/encoders.1/layers.1/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/Constant_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="700" name="Constant_108506" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="701" name="ShapeOf_108507" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="702" name="Broadcast_108508" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="703" name="/encoders.1/layers.1/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/Constant_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="704" name="/encoders.1/layers.1/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/encoders.1/layers.1/Slice_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="705" name="/encoders.1/layers.1/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/layers.1/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="706" name="/encoders.1/layers.1/Concat" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.1/layers.1/Concat_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="707" name="/encoders.1/layers.1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/layers.1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="708" name="/encoders.1/Constant_16" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="1693712" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.1/Constant_16_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="709" name="/encoders.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.1/Reshape_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="710" name="/head/convs.1/convs.1.0/Conv/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1693752" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="711" name="/head/convs.1/convs.1.0/Conv/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1693756" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="712" name="/head/convs.1/convs.1.0/Conv/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1693752" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="713" name="/head/convs.1/convs.1.0/Conv/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1693756" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="714" name="/head/convs.1/convs.1.0/Conv/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="715" name="Constant_197653" type="Const" version="opset1">
			<data element_type="i8" shape="48, 96, 3, 3, 3" offset="1693760" size="124416" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="716" name="Convert_197654" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="717" name="Constant_197655" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1, 1" offset="1818176" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="718" name="/head/convs.1/convs.1.0/Conv/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="719" name="/head/convs.1/convs.1.0/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.1/convs.1.0/Conv_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="720" name="/head/convs.1/convs.1.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/head/convs.1/convs.1.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="721" name="/head/convs.1/convs.1.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.1/convs.1.1/Reshape_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
			</output>
		</layer>
		<layer id="722" name="Constant_108525" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="723" name="MVN_108526" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
			</output>
		</layer>
		<layer id="724" name="/head/convs.1/convs.1.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/convs.1/convs.1.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="725" name="Constant_108529" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="726" name="ShapeOf_108535" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="727" name="ShapeOf_108527" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="728" name="ShapeOf_108528" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="729" name="Constant_108530" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="730" name="Subtract_108531" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="731" name="Broadcast_108532" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="732" name="Concat_108536" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="733" name="Reshape_108537" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="734" name="Multiply_108538" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
			</output>
		</layer>
		<layer id="735" name="/head/convs.1/convs.1.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/convs.1/convs.1.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="736" name="Constant_108539" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="737" name="ShapeOf_108545" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="738" name="Constant_108540" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="739" name="Subtract_108541" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="740" name="Broadcast_108542" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="741" name="Concat_108546" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="742" name="Reshape_108547" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="743" name="/head/convs.1/convs.1.1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.1/convs.1.1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
			</output>
		</layer>
		<layer id="744" name="/head/convs.1/convs.1.1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/head/convs.1/convs.1.1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="745" name="/head/convs.1/convs.1.1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.1/convs.1.1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="746" name="onnx::Mul_1860" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="1818368" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1860,onnx::Mul_1884">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="747" name="/head/convs.1/convs.1.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.1/convs.1.1/Mul_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="748" name="onnx::Add_1861" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="1818560" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1861,onnx::Add_1885">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="749" name="/head/convs.1/convs.1.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.1/convs.1.1/Add_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="750" name="/head/convs.1/convs.1.2/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/head/convs.1/convs.1.2/Relu_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="751" name="model.head.classifiers.1.weight" type="Const" version="opset1">
			<data element_type="f32" shape="17, 48, 1, 1, 1" offset="1818752" size="3264" />
			<output>
				<port id="0" precision="FP32" names="model.head.classifiers.1.weight">
					<dim>17</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="752" name="/head/classifiers.1/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="0, 0, 0" pads_end="0, 0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>17</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/classifiers.1/Conv_output_0">
					<dim>1</dim>
					<dim>17</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="753" name="/fmm_volumes.1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>17</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/fmm_volumes.1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="754" name="/fmm_volumes.1/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/fmm_volumes.1/Constant_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="755" name="/fmm_volumes.1/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" names="/fmm_volumes.1/Constant_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="756" name="Constant_108668" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="757" name="ShapeOf_108669" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="758" name="Broadcast_108670" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="759" name="/fmm_volumes.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/fmm_volumes.1/Constant_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="760" name="/fmm_volumes.1/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/fmm_volumes.1/Slice_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="761" name="/fmm_volumes.1/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/fmm_volumes.1/Constant_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="762" name="/fmm_volumes.1/Concat" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/fmm_volumes.1/Concat_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="763" name="/fmm_volumes.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>17</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.1/Reshape_output_0">
					<dim>1</dim>
					<dim>17</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="764" name="Constant_108678" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="630912" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="765" name="/fmm_volumes.1/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>17</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.1/Transpose_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
				</port>
			</output>
		</layer>
		<layer id="766" name="/fmm_volumes.1/Cast" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/fmm_volumes.1/Cast_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
				</port>
			</output>
		</layer>
		<layer id="767" name="/fmm_volumes.1/Softmax" type="SoftMax" version="opset8">
			<data axis="-1" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/fmm_volumes.1/Softmax_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
				</port>
			</output>
		</layer>
		<layer id="768" name="/fmm_volumes.1/Cast_1" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/fmm_volumes.1/Cast_1_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
				</port>
			</output>
		</layer>
		<layer id="769" name="/fmm_volumes.1/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/fmm_volumes.1/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="770" name="/fmm_volumes.1/Unsqueeze" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.1/Unsqueeze_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="771" name="/fmm_volumes.1/Constant_5" type="Const" version="opset1">
			<data element_type="f32" shape="1, 1250, 17, 1" offset="1822016" size="85000" />
			<output>
				<port id="0" precision="FP32" names="/fmm_volumes.1/Constant_5_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="772" name="/fmm_volumes.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.1/Mul_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="773" name="/fmm_volumes.1/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="1907016" size="24" />
			<output>
				<port id="0" precision="I64" names="/fmm_volumes.1/Constant_6_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="774" name="/fmm_volumes.1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
				</port>
			</output>
		</layer>
		<layer id="775" name="/fmm_volumes.1/Reshape_1/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="776" name="/fmm_volumes.1/Reshape_1/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1907040" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="777" name="/fmm_volumes.1/Reshape_1/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="778" name="/fmm_volumes.1/Reshape_1/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1907040" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="779" name="/fmm_volumes.1/Reshape_1/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
				</port>
			</output>
		</layer>
		<layer id="780" name="Constant_197657" type="Const" version="opset1">
			<data element_type="i8" shape="17, 96" offset="1907044" size="1632" />
			<output>
				<port id="0" precision="I8">
					<dim>17</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="781" name="Convert_197658" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>17</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>17</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="782" name="Constant_197659" type="Const" version="opset1">
			<data element_type="f32" shape="1, 96" offset="1908676" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="783" name="/fmm_volumes.1/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>17</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>17</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="784" name="/fmm_volumes.1/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>17</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>17</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.1/MatMul_output_0">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="785" name="Constant_108691" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="630912" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="786" name="/fmm_volumes.1/Transpose_1" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1250</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.1/Transpose_1_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1250</dim>
				</port>
			</output>
		</layer>
		<layer id="787" name="/fmm_volumes.1/Shape_1" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/fmm_volumes.1/Shape_1_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="788" name="/fmm_volumes.1/Reshape_2" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>1250</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.1/Reshape_2_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="789" name="/fmm_volumes.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.1/Add_output_0">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="790" name="/fmm_volumes.1/Add/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1909060" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="791" name="/fmm_volumes.1/Add/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1909064" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="792" name="/fmm_volumes.1/Add/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1909060" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="793" name="/fmm_volumes.1/Add/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1909064" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="794" name="/fmm_volumes.1/Add/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="795" name="/head/convs.1/convs.1.0_1/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>96</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.1/convs.1.0_1/Conv_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="796" name="/head/convs.1/convs.1.1_1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/head/convs.1/convs.1.1_1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="797" name="/head/convs.1/convs.1.1_1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.1/convs.1.1_1/Reshape_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
			</output>
		</layer>
		<layer id="798" name="Constant_108702" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="799" name="MVN_108703" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
			</output>
		</layer>
		<layer id="800" name="/head/convs.1/convs.1.1_1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/convs.1/convs.1.1_1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="801" name="Constant_108706" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="802" name="ShapeOf_108712" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="803" name="ShapeOf_108704" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="804" name="ShapeOf_108705" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="805" name="Constant_108707" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="806" name="Subtract_108708" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="807" name="Broadcast_108709" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="808" name="Concat_108713" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="809" name="Reshape_108714" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="810" name="Multiply_108715" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
			</output>
		</layer>
		<layer id="811" name="/head/convs.1/convs.1.1_1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/convs.1/convs.1.1_1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="812" name="Constant_108716" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="813" name="ShapeOf_108722" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="814" name="Constant_108717" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="815" name="Subtract_108718" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="816" name="Broadcast_108719" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="817" name="Concat_108723" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="818" name="Reshape_108724" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="819" name="/head/convs.1/convs.1.1_1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.1/convs.1.1_1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
			</output>
		</layer>
		<layer id="820" name="/head/convs.1/convs.1.1_1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/head/convs.1/convs.1.1_1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="821" name="/head/convs.1/convs.1.1_1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>3750</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.1/convs.1.1_1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="822" name="/head/convs.1/convs.1.1_1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.1/convs.1.1_1/Mul_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="823" name="/head/convs.1/convs.1.1_1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.1/convs.1.1_1/Add_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="824" name="/head/convs.1/convs.1.2_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/head/convs.1/convs.1.2_1/Relu_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="825" name="/head/convs.1/convs.1.2_1/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="826" name="/head/convs.1/convs.1.2_1/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1909068" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="827" name="/head/convs.1/convs.1.2_1/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="828" name="/head/convs.1/convs.1.2_1/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1909068" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="829" name="/head/convs.1/convs.1.2_1/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="830" name="Constant_197661" type="Const" version="opset1">
			<data element_type="i8" shape="48, 48, 2, 2, 2" offset="1909072" size="18432" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="831" name="Convert_197662" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="832" name="Constant_197663" type="Const" version="opset1">
			<data element_type="f32" shape="1, 48, 1, 1, 1" offset="1927504" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="833" name="/head/ups.0/ups.0.0/ConvTranspose/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="834" name="/head/ups.0/ups.0.0_1/ConvTranspose" type="ConvolutionBackpropData" version="opset1">
			<data strides="2, 2, 2" dilations="1, 1, 1" pads_begin="0, 0, 0" pads_end="0, 0, 0" auto_pad="explicit" output_padding="0, 0, 0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/ups.0/ups.0.0_1/ConvTranspose_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="835" name="/head/ups.0/ups.0.1_1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/head/ups.0/ups.0.1_1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="836" name="/head/ups.0/ups.0.1_1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/ups.0/ups.0.1_1/Reshape_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="837" name="Constant_108736" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="838" name="MVN_108737" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="839" name="/head/ups.0/ups.0.1_1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/ups.0/ups.0.1_1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="840" name="Constant_108740" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="841" name="ShapeOf_108746" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="842" name="ShapeOf_108738" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="843" name="ShapeOf_108739" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="844" name="Constant_108741" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="845" name="Subtract_108742" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="846" name="Broadcast_108743" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="847" name="Concat_108747" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="848" name="Reshape_108748" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="849" name="Multiply_108749" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="850" name="/head/ups.0/ups.0.1_1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/ups.0/ups.0.1_1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="851" name="Constant_108750" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="852" name="ShapeOf_108756" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="853" name="Constant_108751" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="854" name="Subtract_108752" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="855" name="Broadcast_108753" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="856" name="Concat_108757" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="857" name="Reshape_108758" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="858" name="/head/ups.0/ups.0.1_1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/ups.0/ups.0.1_1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="859" name="/head/ups.0/ups.0.1_1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/head/ups.0/ups.0.1_1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="860" name="/head/ups.0/ups.0.1_1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/ups.0/ups.0.1_1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="861" name="onnx::Mul_1862" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="1927696" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1862,onnx::Mul_1886">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="862" name="/head/ups.0/ups.0.1_1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/ups.0/ups.0.1_1/Mul_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="863" name="onnx::Add_1863" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="1927888" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1863,onnx::Add_1887">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="864" name="/head/ups.0/ups.0.1_1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/ups.0/ups.0.1_1/Add_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="865" name="/head/ups.0/ups.0.2_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/head/ups.0/ups.0.2_1/Relu_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="866" name="model.encoders.0.query" type="Const" version="opset1">
			<data element_type="f32" shape="10000, 48" offset="1928080" size="1920000" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.query">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="867" name="/encoders.0/pos/pos.0/Constant" type="Const" version="opset1">
			<data element_type="f32" shape="10000, 3" offset="3848080" size="120000" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/pos/pos.0/Constant_output_0">
					<dim>10000</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="868" name="model.encoders.0.pos.0.weight" type="Const" version="opset1">
			<data element_type="f32" shape="48, 3" offset="3968080" size="576" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.pos.0.weight">
					<dim>48</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="869" name="/encoders.0/pos/pos.0/Gemm/WithoutBiases" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>10000</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="870" name="Constant_107458" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="871" name="Multiply_107461" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="872" name="Constant_107459" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="873" name="model.encoders.0.pos.0.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="3968656" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.pos.0.bias">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="874" name="Multiply_107462" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="875" name="/encoders.0/pos/pos.0/Gemm" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/pos/pos.0/Gemm_output_0">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="876" name="/encoders.0/pos/pos.1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.0/pos/pos.1/Relu_output_0">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="877" name="model.encoders.0.pos.2.weight" type="Const" version="opset1">
			<data element_type="f32" shape="48, 48" offset="3968848" size="9216" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.pos.2.weight">
					<dim>48</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="878" name="/encoders.0/pos/pos.2/Gemm/WithoutBiases" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="879" name="Constant_107467" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="880" name="Multiply_107470" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="881" name="Constant_107468" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="882" name="model.encoders.0.pos.2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="3978064" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.pos.2.bias">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="883" name="Multiply_107471" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="884" name="/encoders.0/pos/pos.2/Gemm" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/pos/pos.2/Gemm_output_0">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="885" name="/encoders.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/Add_output_0">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="886" name="/encoders.0/Constant_16" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_16_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="887" name="/encoders.0/Unsqueeze_2" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/Unsqueeze_2_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="888" name="/encoders.0/Constant_17" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="533800" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_17_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="889" name="Constant_107480" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="890" name="/encoders.0/Constant_18" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_18_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="891" name="/encoders.0/ConstantOfShape" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/ConstantOfShape_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="892" name="/encoders.0/Constant_19" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_19_output_0" />
			</output>
		</layer>
		<layer id="893" name="/encoders.0/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/Mul_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="894" name="/encoders.0/Equal" type="Equal" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/Equal_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="895" name="/encoders.0/Where" type="Select" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64" names="/encoders.0/Where_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="896" name="/encoders.0/Expand" type="Broadcast" version="opset3">
			<data mode="bidirectional" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/Expand_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="897" name="model.encoders.0.layers.0.attn.out_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="3978256" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.attn.out_proj.bias">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="898" name="/encoders.0/layers.0/attn/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.0/layers.0/attn/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="899" name="/encoders.0/layers.0/attn/Constant_30" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_30_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="900" name="/encoders.0/layers.0/attn/Constant_31" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_31_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="901" name="Constant_107600" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="902" name="ShapeOf_107601" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="903" name="Broadcast_107602" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="904" name="/encoders.0/layers.0/attn/Constant_29" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_29_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="905" name="/encoders.0/layers.0/attn/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/encoders.0/layers.0/attn/Slice_output_0">
					<dim>0</dim>
				</port>
			</output>
		</layer>
		<layer id="906" name="/encoders.0/layers.0/attn/Constant_35" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_35_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="907" name="/encoders.0/layers.0/attn/Constant_33" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_33_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="908" name="/encoders.0/layers.0/attn/Constant_34" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534240" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_34_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="909" name="Constant_107610" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="910" name="ShapeOf_107611" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="911" name="Broadcast_107612" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="912" name="/encoders.0/layers.0/attn/Constant_32" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_32_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="913" name="/encoders.0/layers.0/attn/Slice_1" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/encoders.0/layers.0/attn/Slice_1_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="914" name="/encoders.0/layers.0/attn/Concat_1" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>0</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64" names="/encoders.0/layers.0/attn/Concat_1_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="915" name="/encoders.0/layers.0/attn/Reshape_6" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reshape_6_output_0">
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="916" name="/encoders.0/layers.0/attn/Reshape_6/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="3978448" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="917" name="/encoders.0/layers.0/attn/Reshape_6/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="3978452" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="918" name="/encoders.0/layers.0/attn/Reshape_6/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="3978448" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="919" name="/encoders.0/layers.0/attn/Reshape_6/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="3978452" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="920" name="/encoders.0/layers.0/attn/Reshape_6/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="921" name="Constant_197665" type="Const" version="opset1">
			<data element_type="i8" shape="48, 64, 1, 1" offset="3978456" size="3072" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="922" name="Convert_197666" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="923" name="Constant_197667" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="3981528" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="924" name="/encoders.0/layers.0/attn/value_proj/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="925" name="/encoders.0/layers.0/attn/value_proj/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="0, 0" pads_end="0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>6</dim>
					<dim>48</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="926" name="model.encoders.0.layers.0.attn.value_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="3981720" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.attn.value_proj.bias">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="927" name="Constant_107625" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="928" name="ShapeOf_107631" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="929" name="ShapeOf_107623" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>48</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="930" name="ShapeOf_107624" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="931" name="Constant_107626" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="932" name="Subtract_107627" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="933" name="Broadcast_107628" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="934" name="Concat_107632" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="935" name="Reshape_107633" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="936" name="/encoders.0/layers.0/attn/value_proj/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>48</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/value_proj/Conv_output_0">
					<dim>6</dim>
					<dim>48</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="937" name="/encoders.0/layers.0/attn/Constant_36" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="3981912" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_36_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="938" name="/encoders.0/layers.0/attn/Reshape_7" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>48</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reshape_7_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>12</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="939" name="/encoders.0/layers.0/attn/Constant_38" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="541216" size="16" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_38_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="940" name="Constant_107640" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="941" name="/encoders.0/layers.0/attn/Constant_37" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="541232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_37_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="942" name="/encoders.0/layers.0/attn/ConstantOfShape_1" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/ConstantOfShape_1_output_0">
					<dim>10</dim>
				</port>
			</output>
		</layer>
		<layer id="943" name="/encoders.0/layers.0/attn/Concat_2" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>10</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/Concat_2_output_0">
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="944" name="/encoders.0/layers.0/attn/Constant_39" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="541240" size="16" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_39_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="945" name="/encoders.0/layers.0/attn/Reshape_8" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>12</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/Reshape_8_output_0">
					<dim>6</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="946" name="/encoders.0/layers.0/attn/Constant_41" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_41_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="947" name="/encoders.0/layers.0/attn/Constant_42" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="541256" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_42_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="948" name="/encoders.0/layers.0/attn/Constant_43" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_43_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="949" name="/encoders.0/layers.0/attn/Constant_40" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_40_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="950" name="/encoders.0/layers.0/attn/Slice_2" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>6</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/encoders.0/layers.0/attn/Slice_2_output_0">
					<dim>6</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="951" name="Constant_107650" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="541264" size="16" />
			<output>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="952" name="/encoders.0/layers.0/attn/Transpose_2" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="I64">
					<dim>6</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/Transpose_2_output_0">
					<dim>2</dim>
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="953" name="/encoders.0/layers.0/attn/Constant_44" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_44_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="954" name="/encoders.0/layers.0/attn/Reshape_9" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
					<dim>6</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/Reshape_9_output_0">
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="955" name="/encoders.0/layers.0/attn/Cast_4" type="Convert" version="opset1">
			<data destination_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>12</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.0/layers.0/attn/Cast_4_output_0">
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="956" name="Constant_107658" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="957" name="Split_107659" type="Split" version="opset1">
			<data num_splits="2" />
			<input>
				<port id="0" precision="I64">
					<dim>12</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>6</dim>
				</port>
				<port id="3" precision="I64">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="958" name="Constant_107657" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="959" name="/encoders.0/layers.0/attn/Pad" type="Pad" version="opset12">
			<data pad_mode="constant" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>12</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
				<port id="2" precision="I64">
					<dim>6</dim>
				</port>
				<port id="3" precision="FP32" />
			</input>
			<output>
				<port id="4" precision="FP32" names="/encoders.0/layers.0/attn/Pad_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>12</dim>
					<dim>20</dim>
					<dim>37</dim>
				</port>
			</output>
		</layer>
		<layer id="960" name="Constant_107666" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="541288" size="48" />
			<output>
				<port id="0" precision="I64">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="961" name="/encoders.0/layers.0/attn/Transpose_3" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>12</dim>
					<dim>20</dim>
					<dim>37</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Transpose_3_output_0">
					<dim>1</dim>
					<dim>4</dim>
					<dim>12</dim>
					<dim>20</dim>
					<dim>6</dim>
					<dim>37</dim>
				</port>
			</output>
		</layer>
		<layer id="962" name="/encoders.0/layers.0/attn/Constant_45" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="3981960" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_45_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="963" name="/encoders.0/layers.0/attn/Reshape_10" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>4</dim>
					<dim>12</dim>
					<dim>20</dim>
					<dim>6</dim>
					<dim>37</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reshape_10_output_0">
					<dim>4</dim>
					<dim>12</dim>
					<dim>20</dim>
					<dim>222</dim>
				</port>
			</output>
		</layer>
		<layer id="964" name="Constant_259" type="Const" version="opset1">
			<data element_type="f32" shape="10000, 4" offset="3981992" size="160000" />
			<output>
				<port id="0" precision="FP32" names="onnx::Einsum_211">
					<dim>10000</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="965" name="/encoders.0/Einsum" type="Einsum" version="opset7">
			<data equation="bnij,qj->bnqi" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>10000</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/Einsum_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="966" name="Constant_107416" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="967" name="/encoders.0/Gather" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/encoders.0/Gather_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="968" name="/encoders.0/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="561368" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_2_output_0" />
			</output>
		</layer>
		<layer id="969" name="/encoders.0/Greater" type="Greater" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/Greater_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="970" name="/encoders.0/Constant_5" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_5_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="971" name="/encoders.0/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_6_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="972" name="/encoders.0/Constant_7" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_7_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="973" name="/encoders.0/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="974" name="/encoders.0/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="FP32" names="/encoders.0/Slice_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="975" name="Constant_107428" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="561372" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="976" name="/encoders.0/Constant_8" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="561368" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_8_output_0" />
			</output>
		</layer>
		<layer id="977" name="Maximum_107429" type="Maximum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="978" name="/encoders.0/Clip" type="Minimum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/Clip_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="979" name="/encoders.0/Constant_9" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_9_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="980" name="/encoders.0/Unsqueeze" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/Unsqueeze_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="981" name="/encoders.0/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/Div_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="982" name="/encoders.0/Constant_10" type="Const" version="opset1">
			<data element_type="f32" shape="2" offset="561376" size="8" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_10_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="983" name="/encoders.0/Div_1" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/Div_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="984" name="Constant_107436" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="985" name="/encoders.0/Gather_1" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/encoders.0/Gather_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="986" name="/encoders.0/Constant_11" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_11_output_0" />
			</output>
		</layer>
		<layer id="987" name="/encoders.0/Greater_1" type="Greater" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/Greater_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="988" name="/encoders.0/Constant_12" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_12_output_0" />
			</output>
		</layer>
		<layer id="989" name="/encoders.0/Less" type="Less" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/Less_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="990" name="/encoders.0/And" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/And_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="991" name="Constant_107443" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="992" name="/encoders.0/Gather_2" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/encoders.0/Gather_2_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="993" name="/encoders.0/Constant_13" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_13_output_0" />
			</output>
		</layer>
		<layer id="994" name="/encoders.0/Greater_2" type="Greater" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/Greater_2_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="995" name="/encoders.0/And_1" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/And_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="996" name="/encoders.0/Constant_14" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_14_output_0" />
			</output>
		</layer>
		<layer id="997" name="/encoders.0/Less_1" type="Less" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/Less_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="998" name="/encoders.0/And_2" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/And_2_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="999" name="/encoders.0/And_3" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/And_3_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1000" name="/encoders.0/And_4" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/And_4_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1001" name="/encoders.0/layers.0/attn/Cast" type="Convert" version="opset1">
			<data destination_type="i64" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.0/layers.0/attn/Cast_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1002" name="/encoders.0/layers.0/attn/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="561384" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_output_0" />
			</output>
		</layer>
		<layer id="1003" name="/encoders.0/layers.0/attn/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/Mul_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1004" name="/encoders.0/layers.0/attn/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="1, 6, 1" offset="561392" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1005" name="/encoders.0/layers.0/attn/Sub" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/Sub_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1006" name="Constant_107498" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1007" name="/encoders.0/layers.0/attn/TopK" type="TopK" version="opset11">
			<data axis="1" mode="max" sort="value" index_element_type="i64" stable="false" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/TopK_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
				</port>
				<port id="3" precision="I64" names="/encoders.0/layers.0/attn/TopK_output_1">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1008" name="/encoders.0/layers.0/attn/Constant_17" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="4141992" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_17_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1009" name="/encoders.0/layers.0/attn/Reshape_3" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/Reshape_3_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1010" name="/encoders.0/layers.0/attn/Constant_19" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="4142032" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_19_output_0" />
			</output>
		</layer>
		<layer id="1011" name="/encoders.0/layers.0/attn/Mul_3" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/Mul_3_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1012" name="/encoders.0/layers.0/attn/Cast_3" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.0/layers.0/attn/Cast_3_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1013" name="/encoders.0/layers.0/attn/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1014" name="/encoders.0/layers.0/attn/Unsqueeze" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/Unsqueeze_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1015" name="/encoders.0/layers.0/attn/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="561488" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_6_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1016" name="Constant_107506" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1017" name="/encoders.0/layers.0/attn/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="561520" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1018" name="/encoders.0/layers.0/attn/ConstantOfShape" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/ConstantOfShape_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1019" name="/encoders.0/layers.0/attn/Constant_5" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_5_output_0" />
			</output>
		</layer>
		<layer id="1020" name="/encoders.0/layers.0/attn/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/Mul_1_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1021" name="/encoders.0/layers.0/attn/Equal" type="Equal" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/layers.0/attn/Equal_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1022" name="/encoders.0/layers.0/attn/Constant_7" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="561488" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_7_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1023" name="/encoders.0/layers.0/attn/Where" type="Select" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
				<port id="2" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64" names="/encoders.0/layers.0/attn/Where_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1024" name="/encoders.0/layers.0/attn/Expand" type="Broadcast" version="opset3">
			<data mode="bidirectional" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/attn/Expand_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1025" name="/encoders.0/layers.0/attn/GatherElements_1" type="GatherElements" version="opset6">
			<data axis="1" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/GatherElements_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1026" name="/encoders.0/layers.0/attn/Constant_11" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="4142040" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_11_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="1027" name="/encoders.0/layers.0/attn/Reshape_2" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reshape_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1028" name="model.encoders.0.layers.0.attn.offsets.bias" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="4142088" size="128" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.attn.offsets.bias">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="1029" name="onnx::MatMul_1564" type="Const" version="opset1">
			<data element_type="f32" shape="48, 32" offset="4142216" size="6144" />
			<output>
				<port id="0" precision="FP32" names="onnx::MatMul_1564">
					<dim>48</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="1030" name="/encoders.0/layers.0/attn/offsets/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/offsets/MatMul_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="1031" name="/encoders.0/layers.0/attn/offsets/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>32</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>32</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/offsets/Add_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="1032" name="/encoders.0/layers.0/attn/Constant_9" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="4148360" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_9_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="1033" name="/encoders.0/layers.0/attn/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>32</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reshape_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1034" name="/encoders.0/layers.0/attn/Constant_12" type="Const" version="opset1">
			<data element_type="f32" shape="2" offset="4148408" size="8" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_12_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1035" name="/encoders.0/layers.0/attn/Div_1" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Div_1_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1036" name="/encoders.0/layers.0/attn/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Add_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1037" name="Constant_107547" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="534240" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1038" name="/encoders.0/layers.0/attn/Gather" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/encoders.0/layers.0/attn/Gather_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1039" name="/encoders.0/layers.0/attn/Constant_13" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4148416" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_13_output_0" />
			</output>
		</layer>
		<layer id="1040" name="/encoders.0/layers.0/attn/Mul_2" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Mul_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1041" name="/encoders.0/layers.0/attn/Constant_14" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574052" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_14_output_0" />
			</output>
		</layer>
		<layer id="1042" name="/encoders.0/layers.0/attn/Sub_1" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Sub_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1043" name="/encoders.0/layers.0/attn/Add_1" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Add_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1044" name="/encoders.0/layers.0/attn/Constant_20" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574052" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_20_output_0" />
			</output>
		</layer>
		<layer id="1045" name="/encoders.0/layers.0/attn/Add_2" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Add_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1046" name="Constant_107569" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1047" name="/encoders.0/layers.0/attn/Constant_21" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4148420" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_21_output_0" />
			</output>
		</layer>
		<layer id="1048" name="/encoders.0/layers.0/attn/Reciprocal" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="true" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reciprocal_output_0" />
			</output>
		</layer>
		<layer id="1049" name="/encoders.0/layers.0/attn/Constant_22" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574060" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_22_output_0" />
			</output>
		</layer>
		<layer id="1050" name="/encoders.0/layers.0/attn/Mul_4" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Mul_4_output_0" />
			</output>
		</layer>
		<layer id="1051" name="/encoders.0/layers.0/attn/Mul_5" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Mul_5_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1052" name="/encoders.0/layers.0/attn/Constant_23" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_23_output_0" />
			</output>
		</layer>
		<layer id="1053" name="/encoders.0/layers.0/attn/Sub_2" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Sub_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1054" name="/encoders.0/layers.0/attn/Constant_26" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_26_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1055" name="/encoders.0/layers.0/attn/Unsqueeze_1" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Unsqueeze_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1056" name="Constant_107576" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="534240" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1057" name="/encoders.0/layers.0/attn/Gather_1" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/encoders.0/layers.0/attn/Gather_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1058" name="/encoders.0/layers.0/attn/Constant_24" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574060" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_24_output_0" />
			</output>
		</layer>
		<layer id="1059" name="/encoders.0/layers.0/attn/Mul_6" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Mul_6_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1060" name="/encoders.0/layers.0/attn/Constant_25" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_25_output_0" />
			</output>
		</layer>
		<layer id="1061" name="/encoders.0/layers.0/attn/Sub_3" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Sub_3_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1062" name="/encoders.0/layers.0/attn/Constant_27" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_27_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1063" name="/encoders.0/layers.0/attn/Unsqueeze_2" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Unsqueeze_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1064" name="/encoders.0/layers.0/attn/Concat" type="Concat" version="opset1">
			<data axis="-1" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Concat_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1065" name="Constant_107587" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="574064" size="48" />
			<output>
				<port id="0" precision="I64">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="1066" name="/encoders.0/layers.0/attn/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Transpose_output_0">
					<dim>1</dim>
					<dim>4</dim>
					<dim>10000</dim>
					<dim>2</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1067" name="/encoders.0/layers.0/attn/Constant_28" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="4148424" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_28_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1068" name="/encoders.0/layers.0/attn/Reshape_4" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>4</dim>
					<dim>10000</dim>
					<dim>2</dim>
					<dim>4</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reshape_4_output_0">
					<dim>4</dim>
					<dim>10000</dim>
					<dim>8</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1069" name="/encoders.0/layers.0/attn/GridSample" type="GridSample" version="opset9">
			<data align_corners="false" mode="bilinear" padding_mode="zeros" />
			<input>
				<port id="0" precision="FP32">
					<dim>4</dim>
					<dim>12</dim>
					<dim>20</dim>
					<dim>222</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>4</dim>
					<dim>10000</dim>
					<dim>8</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/GridSample_output_0">
					<dim>4</dim>
					<dim>12</dim>
					<dim>10000</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1070" name="model.encoders.0.layers.0.attn.weights.bias" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="4148456" size="64" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.attn.weights.bias">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1071" name="onnx::MatMul_1572" type="Const" version="opset1">
			<data element_type="f32" shape="48, 16" offset="4148520" size="3072" />
			<output>
				<port id="0" precision="FP32" names="onnx::MatMul_1572">
					<dim>48</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1072" name="/encoders.0/layers.0/attn/weights/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/weights/MatMul_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1073" name="/encoders.0/layers.0/attn/weights/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/weights/Add_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1074" name="/encoders.0/layers.0/attn/Constant_10" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="4151592" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_10_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1075" name="/encoders.0/layers.0/attn/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reshape_1_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1076" name="/encoders.0/layers.0/attn/Softmax" type="SoftMax" version="opset8">
			<data axis="-1" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.0/layers.0/attn/Softmax_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1077" name="/encoders.0/layers.0/attn/GatherElements" type="GatherElements" version="opset6">
			<data axis="1" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/layers.0/attn/GatherElements_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1078" name="/encoders.0/layers.0/attn/Cast_1" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.0/layers.0/attn/Cast_1_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1079" name="Constant_107525" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="561372" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1080" name="/encoders.0/layers.0/attn/Constant_8" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_8_output_0" />
			</output>
		</layer>
		<layer id="1081" name="/encoders.0/layers.0/attn/ReduceSum" type="ReduceSum" version="opset1">
			<data keep_dims="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/ReduceSum_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1082" name="Maximum_107526" type="Maximum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1083" name="/encoders.0/layers.0/attn/Clip" type="Minimum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Clip_output_0">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1084" name="/encoders.0/layers.0/attn/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Div_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1085" name="/encoders.0/layers.0/attn/Constant_18" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="4141992" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_18_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1086" name="/encoders.0/layers.0/attn/Reshape_5" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reshape_5_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1087" name="/encoders.0/layers.0/attn/Mul_7" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Mul_7_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1088" name="/encoders.0/layers.0/attn/Constant_15" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="580392" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_15_output_0" />
			</output>
		</layer>
		<layer id="1089" name="/encoders.0/layers.0/attn/Greater" type="Greater" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/layers.0/attn/Greater_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1090" name="/encoders.0/layers.0/attn/Constant_16" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4148416" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_16_output_0" />
			</output>
		</layer>
		<layer id="1091" name="/encoders.0/layers.0/attn/Less" type="Less" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/layers.0/attn/Less_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1092" name="/encoders.0/layers.0/attn/And" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/layers.0/attn/And_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1093" name="/encoders.0/layers.0/attn/Cast_2" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.0/layers.0/attn/Cast_2_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1094" name="/encoders.0/layers.0/attn/Mul_8" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Mul_8_output_0">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1095" name="Constant_107594" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="580400" size="40" />
			<output>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1096" name="/encoders.0/layers.0/attn/Transpose_1" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>2</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Transpose_1_output_0">
					<dim>1</dim>
					<dim>4</dim>
					<dim>10000</dim>
					<dim>2</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1097" name="/encoders.0/layers.0/attn/Constant_46" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="4151632" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_46_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1098" name="/encoders.0/layers.0/attn/Reshape_11" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>4</dim>
					<dim>10000</dim>
					<dim>2</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reshape_11_output_0">
					<dim>4</dim>
					<dim>1</dim>
					<dim>10000</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1099" name="/encoders.0/layers.0/attn/Mul_9" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>4</dim>
					<dim>12</dim>
					<dim>10000</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>4</dim>
					<dim>1</dim>
					<dim>10000</dim>
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Mul_9_output_0">
					<dim>4</dim>
					<dim>12</dim>
					<dim>10000</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1100" name="/encoders.0/layers.0/attn/ReduceSum_1" type="ReduceSum" version="opset1">
			<data keep_dims="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>4</dim>
					<dim>12</dim>
					<dim>10000</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/ReduceSum_1_output_0">
					<dim>4</dim>
					<dim>12</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1101" name="/encoders.0/layers.0/attn/Constant_47" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="4151664" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_47_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1102" name="/encoders.0/layers.0/attn/Reshape_12" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>4</dim>
					<dim>12</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reshape_12_output_0">
					<dim>1</dim>
					<dim>4</dim>
					<dim>12</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1103" name="Constant_107678" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="580504" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1104" name="/encoders.0/layers.0/attn/Transpose_4" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>4</dim>
					<dim>12</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Transpose_4_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="1105" name="/encoders.0/layers.0/attn/Constant_48" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="4151696" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_48_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1106" name="/encoders.0/layers.0/attn/Reshape_13" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>4</dim>
					<dim>12</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reshape_13_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1107" name="/encoders.0/layers.0/attn/Reshape_13/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4151720" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1108" name="/encoders.0/layers.0/attn/Reshape_13/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4151724" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1109" name="/encoders.0/layers.0/attn/Reshape_13/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4151720" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1110" name="/encoders.0/layers.0/attn/Reshape_13/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4151724" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1111" name="/encoders.0/layers.0/attn/Reshape_13/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1112" name="Constant_197669" type="Const" version="opset1">
			<data element_type="i8" shape="48, 48" offset="4151728" size="2304" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1113" name="Convert_197670" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1114" name="Constant_197671" type="Const" version="opset1">
			<data element_type="f32" shape="1, 48" offset="4154032" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1115" name="/encoders.0/layers.0/attn/out_proj/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1116" name="/encoders.0/layers.0/attn/out_proj/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/out_proj/MatMul_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1117" name="/encoders.0/layers.0/attn/out_proj/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/out_proj/Add_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1118" name="/encoders.0/layers.0/attn/Constant_49" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="4154224" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_49_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1119" name="/encoders.0/layers.0/attn/Reshape_14" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reshape_14_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1120" name="/encoders.0/layers.0/attn/Constant_50" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_50_output_0" />
			</output>
		</layer>
		<layer id="1121" name="/encoders.0/layers.0/attn/Greater_1" type="Greater" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/encoders.0/layers.0/attn/Greater_1_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1122" name="/encoders.0/layers.0/attn/Cast_5" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.0/layers.0/attn/Cast_5_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1123" name="/encoders.0/layers.0/attn/Mul_10" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Mul_10_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1124" name="/encoders.0/layers.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/Add_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1125" name="Constant_107697" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1126" name="Constant_107696" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1127" name="Constant_107695" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1128" name="Range_107698" type="Range" version="opset4">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1129" name="MVN_107699" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1130" name="model.encoders.0.layers.0.norm1.weight" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="4154248" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.norm1.weight">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1131" name="Multiply_107707" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1132" name="model.encoders.0.layers.0.norm1.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="4154440" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.norm1.bias">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1133" name="/encoders.0/layers.0/norm1/LayerNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/norm1/LayerNormalization_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1134" name="model.encoders.0.layers.0.ffn.2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="4154632" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1135" name="model.encoders.0.layers.0.ffn.0.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="4154824" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1136" name="/encoders.0/layers.0/ffn/ffn.0/MatMul/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4155208" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1137" name="/encoders.0/layers.0/ffn/ffn.0/MatMul/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4155212" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1138" name="/encoders.0/layers.0/ffn/ffn.0/MatMul/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4155208" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1139" name="/encoders.0/layers.0/ffn/ffn.0/MatMul/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4155212" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1140" name="/encoders.0/layers.0/ffn/ffn.0/MatMul/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1141" name="Constant_197673" type="Const" version="opset1">
			<data element_type="i8" shape="48, 96" offset="4155216" size="4608" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1142" name="Convert_197674" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1143" name="Constant_197675" type="Const" version="opset1">
			<data element_type="f32" shape="1, 96" offset="4159824" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1144" name="/encoders.0/layers.0/ffn/ffn.0/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1145" name="/encoders.0/layers.0/ffn/ffn.0/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/ffn/ffn.0/MatMul_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1146" name="/encoders.0/layers.0/ffn/ffn.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/ffn/ffn.0/Add_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1147" name="/encoders.0/layers.0/ffn/ffn.1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.0/layers.0/ffn/ffn.1/Relu_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1148" name="/encoders.0/layers.0/ffn/ffn.1/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1149" name="/encoders.0/layers.0/ffn/ffn.1/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4160208" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1150" name="/encoders.0/layers.0/ffn/ffn.1/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1151" name="/encoders.0/layers.0/ffn/ffn.1/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4160208" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1152" name="/encoders.0/layers.0/ffn/ffn.1/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1153" name="Constant_197677" type="Const" version="opset1">
			<data element_type="i8" shape="96, 48" offset="4160212" size="4608" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1154" name="Convert_197678" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1155" name="Constant_197679" type="Const" version="opset1">
			<data element_type="f32" shape="1, 48" offset="4164820" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1156" name="/encoders.0/layers.0/ffn/ffn.2/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1157" name="/encoders.0/layers.0/ffn/ffn.2/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/ffn/ffn.2/MatMul_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1158" name="/encoders.0/layers.0/ffn/ffn.2/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/ffn/ffn.2/Add_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1159" name="/encoders.0/layers.0/Add_1" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/Add_1_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1160" name="Constant_107723" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1161" name="Constant_107722" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1162" name="Constant_107721" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1163" name="Range_107724" type="Range" version="opset4">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1164" name="MVN_107725" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1165" name="model.encoders.0.layers.0.norm2.weight" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="4165012" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.norm2.weight">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1166" name="Multiply_107733" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1167" name="model.encoders.0.layers.0.norm2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="4165204" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.norm2.bias">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1168" name="/encoders.0/layers.0/norm2/LayerNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/norm2/LayerNormalization_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1169" name="Constant_107735" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="630912" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1170" name="/encoders.0/layers.0/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/Transpose_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1171" name="/encoders.0/layers.0/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="4165400" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/Constant_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1172" name="/encoders.0/layers.0/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/Reshape_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1173" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4165440" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1174" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4165444" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1175" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4165440" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1176" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4165444" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1177" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1178" name="Constant_197681" type="Const" version="opset1">
			<data element_type="i8" shape="48, 48, 3, 3, 3" offset="4165448" size="62208" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1179" name="Convert_197682" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1180" name="Constant_197683" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1, 1" offset="4227656" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1181" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1182" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1183" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/conv/conv.0/conv.0.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1184" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/conv/conv.0/conv.0.1/Reshape_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1185" name="Constant_107746" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1186" name="MVN_107747" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1187" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/conv/conv.0/conv.0.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1188" name="Constant_107750" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1189" name="ShapeOf_107756" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1190" name="ShapeOf_107748" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1191" name="ShapeOf_107749" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1192" name="Constant_107751" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1193" name="Subtract_107752" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1194" name="Broadcast_107753" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1195" name="Concat_107757" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1196" name="Reshape_107758" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1197" name="Multiply_107759" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1198" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/conv/conv.0/conv.0.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1199" name="Constant_107760" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1200" name="ShapeOf_107766" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1201" name="Constant_107761" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1202" name="Subtract_107762" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1203" name="Broadcast_107763" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1204" name="Concat_107767" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1205" name="Reshape_107768" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1206" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/conv/conv.0/conv.0.1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1207" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.0/layers.0/conv/conv.0/conv.0.1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1208" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/conv/conv.0/conv.0.1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1209" name="onnx::Mul_1648" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4227848" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1648">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1210" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/conv/conv.0/conv.0.1/Mul_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1211" name="onnx::Add_1649" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4228040" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1649">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1212" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/conv/conv.0/conv.0.1/Add_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1213" name="/encoders.0/layers.0/conv/conv.0/conv.0.2/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.0/layers.0/conv/conv.0/conv.0.2/Relu_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1214" name="/encoders.0/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1215" name="/encoders.0/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4228232" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1216" name="/encoders.0/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1217" name="/encoders.0/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4228232" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1218" name="/encoders.0/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1219" name="Constant_197685" type="Const" version="opset1">
			<data element_type="i8" shape="48, 48, 3, 3, 3" offset="4228236" size="62208" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1220" name="Convert_197686" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1221" name="Constant_197687" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1, 1" offset="4290444" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1222" name="/encoders.0/layers.0/conv/conv.1/conv.1.0/Conv/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1223" name="/encoders.0/layers.0/conv/conv.1/conv.1.0/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/conv/conv.1/conv.1.0/Conv_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1224" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/conv/conv.1/conv.1.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1225" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/conv/conv.1/conv.1.1/Reshape_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1226" name="Constant_107784" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1227" name="MVN_107785" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1228" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/conv/conv.1/conv.1.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1229" name="Constant_107788" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1230" name="ShapeOf_107794" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1231" name="ShapeOf_107786" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1232" name="ShapeOf_107787" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1233" name="Constant_107789" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1234" name="Subtract_107790" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1235" name="Broadcast_107791" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1236" name="Concat_107795" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1237" name="Reshape_107796" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1238" name="Multiply_107797" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1239" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/conv/conv.1/conv.1.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1240" name="Constant_107798" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1241" name="ShapeOf_107804" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1242" name="Constant_107799" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1243" name="Subtract_107800" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1244" name="Broadcast_107801" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1245" name="Concat_107805" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1246" name="Reshape_107806" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1247" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/conv/conv.1/conv.1.1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1248" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.0/layers.0/conv/conv.1/conv.1.1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1249" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/conv/conv.1/conv.1.1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1250" name="onnx::Mul_1650" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4290636" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1650">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1251" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/conv/conv.1/conv.1.1/Mul_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1252" name="onnx::Add_1651" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4290828" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1651">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1253" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/conv/conv.1/conv.1.1/Add_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1254" name="/encoders.0/layers.0/conv/conv.1/conv.1.2/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/encoders.0/layers.0/conv/conv.1/conv.1.2/Relu_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1255" name="/encoders.0/layers.0/Add_2" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/Add_2_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1256" name="/encoders.0/layers.0/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/encoders.0/layers.0/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1257" name="/encoders.0/layers.0/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/Constant_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1258" name="/encoders.0/layers.0/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/Constant_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1259" name="Constant_107820" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1260" name="ShapeOf_107821" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1261" name="Broadcast_107822" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1262" name="/encoders.0/layers.0/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/Constant_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1263" name="/encoders.0/layers.0/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/encoders.0/layers.0/Slice_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1264" name="/encoders.0/layers.0/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1265" name="/encoders.0/layers.0/Concat" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/encoders.0/layers.0/Concat_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1266" name="/encoders.0/layers.0/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/Reshape_1_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1267" name="/encoders.0/Constant_20" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="4291024" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_20_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1268" name="/encoders.0/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/Reshape_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1269" name="/head/ups.0/ups.0.0/ConvTranspose/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1270" name="/head/ups.0/ups.0.0/ConvTranspose/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4291064" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1271" name="/head/ups.0/ups.0.0/ConvTranspose/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1272" name="/head/ups.0/ups.0.0/ConvTranspose/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4291064" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1273" name="/head/ups.0/ups.0.0/ConvTranspose/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1274" name="/head/ups.0/ups.0.0/ConvTranspose" type="ConvolutionBackpropData" version="opset1">
			<data strides="2, 2, 2" dilations="1, 1, 1" pads_begin="0, 0, 0" pads_end="0, 0, 0" auto_pad="explicit" output_padding="0, 0, 0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>25</dim>
					<dim>25</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/ups.0/ups.0.0/ConvTranspose_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1275" name="/head/ups.0/ups.0.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/head/ups.0/ups.0.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1276" name="/head/ups.0/ups.0.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/ups.0/ups.0.1/Reshape_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1277" name="Constant_108563" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1278" name="MVN_108564" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1279" name="/head/ups.0/ups.0.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/ups.0/ups.0.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1280" name="Constant_108567" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1281" name="ShapeOf_108573" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1282" name="ShapeOf_108565" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1283" name="ShapeOf_108566" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1284" name="Constant_108568" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1285" name="Subtract_108569" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1286" name="Broadcast_108570" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1287" name="Concat_108574" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1288" name="Reshape_108575" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1289" name="Multiply_108576" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1290" name="/head/ups.0/ups.0.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/ups.0/ups.0.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1291" name="Constant_108577" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1292" name="ShapeOf_108583" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1293" name="Constant_108578" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1294" name="Subtract_108579" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1295" name="Broadcast_108580" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1296" name="Concat_108584" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1297" name="Reshape_108585" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1298" name="/head/ups.0/ups.0.1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/ups.0/ups.0.1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1299" name="/head/ups.0/ups.0.1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/head/ups.0/ups.0.1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1300" name="/head/ups.0/ups.0.1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/ups.0/ups.0.1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1301" name="/head/ups.0/ups.0.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/ups.0/ups.0.1/Mul_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1302" name="/head/ups.0/ups.0.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/ups.0/ups.0.1/Add_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1303" name="/head/ups.0/ups.0.2/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/head/ups.0/ups.0.2/Relu_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1304" name="/head/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/Add_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1305" name="/head/Add/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4291068" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1306" name="/head/Add/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4291072" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1307" name="/head/Add/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4291068" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1308" name="/head/Add/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4291072" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1309" name="/head/Add/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1310" name="Constant_197689" type="Const" version="opset1">
			<data element_type="i8" shape="48, 48, 3, 3, 3" offset="4291076" size="62208" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1311" name="Convert_197690" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1312" name="Constant_197691" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1, 1" offset="4353284" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1313" name="/head/convs.0/convs.0.0/Conv/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1314" name="/head/convs.0/convs.0.0/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.0/convs.0.0/Conv_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1315" name="/head/convs.0/convs.0.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/head/convs.0/convs.0.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1316" name="/head/convs.0/convs.0.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.0/convs.0.1/Reshape_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1317" name="Constant_108600" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1318" name="MVN_108601" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1319" name="/head/convs.0/convs.0.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/convs.0/convs.0.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1320" name="Constant_108604" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1321" name="ShapeOf_108610" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1322" name="ShapeOf_108602" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1323" name="ShapeOf_108603" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1324" name="Constant_108605" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1325" name="Subtract_108606" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1326" name="Broadcast_108607" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1327" name="Concat_108611" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1328" name="Reshape_108612" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1329" name="Multiply_108613" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1330" name="/head/convs.0/convs.0.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/convs.0/convs.0.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1331" name="Constant_108614" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1332" name="ShapeOf_108620" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1333" name="Constant_108615" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1334" name="Subtract_108616" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1335" name="Broadcast_108617" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1336" name="Concat_108621" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1337" name="Reshape_108622" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1338" name="/head/convs.0/convs.0.1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.0/convs.0.1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1339" name="/head/convs.0/convs.0.1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/head/convs.0/convs.0.1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1340" name="/head/convs.0/convs.0.1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.0/convs.0.1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1341" name="onnx::Mul_1864" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4353476" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1864,onnx::Mul_1888">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1342" name="/head/convs.0/convs.0.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.0/convs.0.1/Mul_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1343" name="onnx::Add_1865" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4353668" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1865,onnx::Add_1889">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1344" name="/head/convs.0/convs.0.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.0/convs.0.1/Add_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1345" name="/head/convs.0/convs.0.2/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/head/convs.0/convs.0.2/Relu_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1346" name="model.head.classifiers.0.weight" type="Const" version="opset1">
			<data element_type="f32" shape="17, 48, 1, 1, 1" offset="4353860" size="3264" />
			<output>
				<port id="0" precision="FP32" names="model.head.classifiers.0.weight">
					<dim>17</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1347" name="/head/classifiers.0/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="0, 0, 0" pads_end="0, 0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>17</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/classifiers.0/Conv_output_0">
					<dim>1</dim>
					<dim>17</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1348" name="/fmm_volumes.0/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>17</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/fmm_volumes.0/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1349" name="/fmm_volumes.0/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/fmm_volumes.0/Constant_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1350" name="/fmm_volumes.0/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" names="/fmm_volumes.0/Constant_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1351" name="Constant_108636" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1352" name="ShapeOf_108637" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1353" name="Broadcast_108638" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1354" name="/fmm_volumes.0/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/fmm_volumes.0/Constant_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1355" name="/fmm_volumes.0/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/fmm_volumes.0/Slice_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1356" name="/fmm_volumes.0/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/fmm_volumes.0/Constant_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1357" name="/fmm_volumes.0/Concat" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/fmm_volumes.0/Concat_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1358" name="/fmm_volumes.0/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>17</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.0/Reshape_output_0">
					<dim>1</dim>
					<dim>17</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1359" name="Constant_108646" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="630912" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1360" name="/fmm_volumes.0/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>17</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.0/Transpose_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
				</port>
			</output>
		</layer>
		<layer id="1361" name="/fmm_volumes.0/Cast" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/fmm_volumes.0/Cast_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
				</port>
			</output>
		</layer>
		<layer id="1362" name="/fmm_volumes.0/Softmax" type="SoftMax" version="opset8">
			<data axis="-1" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/fmm_volumes.0/Softmax_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
				</port>
			</output>
		</layer>
		<layer id="1363" name="/fmm_volumes.0/Cast_1" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/fmm_volumes.0/Cast_1_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
				</port>
			</output>
		</layer>
		<layer id="1364" name="/fmm_volumes.0/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/fmm_volumes.0/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1365" name="/fmm_volumes.0/Unsqueeze" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.0/Unsqueeze_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1366" name="/fmm_volumes.0/Constant_5" type="Const" version="opset1">
			<data element_type="f32" shape="1, 10000, 17, 1" offset="4357124" size="680000" />
			<output>
				<port id="0" precision="FP32" names="/fmm_volumes.0/Constant_5_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1367" name="/fmm_volumes.0/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.0/Mul_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1368" name="/fmm_volumes.0/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="1907016" size="24" />
			<output>
				<port id="0" precision="I64" names="/fmm_volumes.0/Constant_6_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1369" name="/fmm_volumes.0/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.0/Reshape_1_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
				</port>
			</output>
		</layer>
		<layer id="1370" name="/fmm_volumes.0/Reshape_1/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1371" name="/fmm_volumes.0/Reshape_1/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="5037124" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1372" name="/fmm_volumes.0/Reshape_1/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1373" name="/fmm_volumes.0/Reshape_1/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="5037124" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1374" name="/fmm_volumes.0/Reshape_1/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
				</port>
			</output>
		</layer>
		<layer id="1375" name="Constant_197693" type="Const" version="opset1">
			<data element_type="i8" shape="17, 48" offset="5037128" size="816" />
			<output>
				<port id="0" precision="I8">
					<dim>17</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1376" name="Convert_197694" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>17</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>17</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1377" name="Constant_197695" type="Const" version="opset1">
			<data element_type="f32" shape="1, 48" offset="5037944" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1378" name="/fmm_volumes.0/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>17</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>17</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1379" name="/fmm_volumes.0/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>17</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>17</dim>
					<dim>48</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.0/MatMul_output_0">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1380" name="Constant_108659" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="630912" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1381" name="/fmm_volumes.0/Transpose_1" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>10000</dim>
					<dim>48</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.0/Transpose_1_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="1382" name="/fmm_volumes.0/Shape_1" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/fmm_volumes.0/Shape_1_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1383" name="/fmm_volumes.0/Reshape_2" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>10000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.0/Reshape_2_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1384" name="/fmm_volumes.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/fmm_volumes.0/Add_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1385" name="/head_1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head_1/Add_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1386" name="/head_1/Add/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="5038136" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1387" name="/head_1/Add/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="5038140" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1388" name="/head_1/Add/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="5038136" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1389" name="/head_1/Add/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="5038140" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1390" name="/head_1/Add/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1391" name="/head/convs.0/convs.0.0_1/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.0/convs.0.0_1/Conv_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1392" name="/head/convs.0/convs.0.1_1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/head/convs.0/convs.0.1_1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1393" name="/head/convs.0/convs.0.1_1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.0/convs.0.1_1/Reshape_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1394" name="Constant_108772" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1395" name="MVN_108773" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1396" name="/head/convs.0/convs.0.1_1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/convs.0/convs.0.1_1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1397" name="Constant_108776" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1398" name="ShapeOf_108782" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1399" name="ShapeOf_108774" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1400" name="ShapeOf_108775" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1401" name="Constant_108777" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1402" name="Subtract_108778" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1403" name="Broadcast_108779" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1404" name="Concat_108783" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1405" name="Reshape_108784" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1406" name="Multiply_108785" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1407" name="/head/convs.0/convs.0.1_1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/convs.0/convs.0.1_1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1408" name="Constant_108786" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1409" name="ShapeOf_108792" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1410" name="Constant_108787" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1411" name="Subtract_108788" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1412" name="Broadcast_108789" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1413" name="Concat_108793" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1414" name="Reshape_108794" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1415" name="/head/convs.0/convs.0.1_1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.0/convs.0.1_1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
			</output>
		</layer>
		<layer id="1416" name="/head/convs.0/convs.0.1_1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/head/convs.0/convs.0.1_1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1417" name="/head/convs.0/convs.0.1_1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>30000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.0/convs.0.1_1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1418" name="/head/convs.0/convs.0.1_1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.0/convs.0.1_1/Mul_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1419" name="/head/convs.0/convs.0.1_1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/convs.0/convs.0.1_1/Add_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1420" name="/head/convs.0/convs.0.2_1/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/head/convs.0/convs.0.2_1/Relu_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1421" name="/head/convs.0/convs.0.2_1/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1422" name="/head/convs.0/convs.0.2_1/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="5038144" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1423" name="/head/convs.0/convs.0.2_1/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1424" name="/head/convs.0/convs.0.2_1/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="5038144" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1425" name="/head/convs.0/convs.0.2_1/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1426" name="Constant_197697" type="Const" version="opset1">
			<data element_type="i8" shape="48, 48, 2, 2, 2" offset="5038148" size="18432" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1427" name="Convert_197698" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1428" name="Constant_197699" type="Const" version="opset1">
			<data element_type="f32" shape="1, 48, 1, 1, 1" offset="5056580" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1429" name="/head/final_up/final_up.0/ConvTranspose/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1430" name="/head/final_up/final_up.0/ConvTranspose" type="ConvolutionBackpropData" version="opset1">
			<data strides="2, 2, 2" dilations="1, 1, 1" pads_begin="0, 0, 0" pads_end="0, 0, 0" auto_pad="explicit" output_padding="0, 0, 0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>50</dim>
					<dim>50</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>48</dim>
					<dim>2</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/final_up/final_up.0/ConvTranspose_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1431" name="/head/final_up/final_up.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/head/final_up/final_up.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1432" name="/head/final_up/final_up.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/final_up/final_up.1/Reshape_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>240000</dim>
				</port>
			</output>
		</layer>
		<layer id="1433" name="Constant_108807" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1434" name="MVN_108808" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>240000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>240000</dim>
				</port>
			</output>
		</layer>
		<layer id="1435" name="/head/final_up/final_up.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/final_up/final_up.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1436" name="Constant_108811" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1437" name="ShapeOf_108817" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1438" name="ShapeOf_108809" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>240000</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1439" name="ShapeOf_108810" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1440" name="Constant_108812" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1441" name="Subtract_108813" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1442" name="Broadcast_108814" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1443" name="Concat_108818" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1444" name="Reshape_108819" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1445" name="Multiply_108820" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>240000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>240000</dim>
				</port>
			</output>
		</layer>
		<layer id="1446" name="/head/final_up/final_up.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/final_up/final_up.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1447" name="Constant_108821" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1448" name="ShapeOf_108827" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1449" name="Constant_108822" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1450" name="Subtract_108823" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1451" name="Broadcast_108824" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1452" name="Concat_108828" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1453" name="Reshape_108829" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>16</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1454" name="/head/final_up/final_up.1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>240000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/final_up/final_up.1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>16</dim>
					<dim>240000</dim>
				</port>
			</output>
		</layer>
		<layer id="1455" name="/head/final_up/final_up.1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/head/final_up/final_up.1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1456" name="/head/final_up/final_up.1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>16</dim>
					<dim>240000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/final_up/final_up.1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1457" name="onnx::Mul_1890" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="5056772" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1890">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1458" name="/head/final_up/final_up.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/final_up/final_up.1/Mul_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1459" name="onnx::Add_1891" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="5056964" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1891">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1460" name="/head/final_up/final_up.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/final_up/final_up.1/Add_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1461" name="/head/final_up/final_up.2/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/head/final_up/final_up.2/Relu_output_0">
					<dim>1</dim>
					<dim>48</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1462" name="/head/final_up/final_up.2/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1463" name="/head/final_up/final_up.2/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="5057156" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1464" name="/head/final_up/final_up.2/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1465" name="/head/final_up/final_up.2/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="5057156" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1466" name="/head/final_up/final_up.2/Relu/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1467" name="Constant_197701" type="Const" version="opset1">
			<data element_type="i8" shape="24, 48, 3, 3, 3" offset="5057160" size="31104" />
			<output>
				<port id="0" precision="I8">
					<dim>24</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1468" name="Convert_197702" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>24</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>24</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1469" name="Constant_197703" type="Const" version="opset1">
			<data element_type="f32" shape="24, 1, 1, 1, 1" offset="5088264" size="96" />
			<output>
				<port id="0" precision="FP32">
					<dim>24</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1470" name="/head/final_conv/final_conv.0/Conv/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>24</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>24</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>24</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1471" name="/head/final_conv/final_conv.0/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="1, 1, 1" pads_end="1, 1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>24</dim>
					<dim>48</dim>
					<dim>3</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/final_conv/final_conv.0/Conv_output_0">
					<dim>1</dim>
					<dim>24</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1472" name="/head/final_conv/final_conv.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="5088360" size="24" />
			<output>
				<port id="0" precision="I64" names="/head/final_conv/final_conv.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1473" name="/head/final_conv/final_conv.1/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>24</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/final_conv/final_conv.1/Reshape_output_0">
					<dim>1</dim>
					<dim>12</dim>
					<dim>160000</dim>
				</port>
			</output>
		</layer>
		<layer id="1474" name="Constant_108845" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1475" name="MVN_108846" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>12</dim>
					<dim>160000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>12</dim>
					<dim>160000</dim>
				</port>
			</output>
		</layer>
		<layer id="1476" name="/head/final_conv/final_conv.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="12" offset="5088384" size="48" />
			<output>
				<port id="0" precision="FP32" names="/head/final_conv/final_conv.1/Constant_1_output_0">
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="1477" name="Constant_108849" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1478" name="ShapeOf_108855" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>12</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1479" name="ShapeOf_108847" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>12</dim>
					<dim>160000</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1480" name="ShapeOf_108848" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1481" name="Constant_108850" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1482" name="Subtract_108851" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1483" name="Broadcast_108852" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1484" name="Concat_108856" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1485" name="Reshape_108857" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>12</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>12</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1486" name="Multiply_108858" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>12</dim>
					<dim>160000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>12</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>12</dim>
					<dim>160000</dim>
				</port>
			</output>
		</layer>
		<layer id="1487" name="/head/final_conv/final_conv.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="12" offset="5088432" size="48" />
			<output>
				<port id="0" precision="FP32" names="/head/final_conv/final_conv.1/Constant_2_output_0">
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="1488" name="Constant_108859" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1489" name="ShapeOf_108865" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>12</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1490" name="Constant_108860" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1491" name="Subtract_108861" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1492" name="Broadcast_108862" type="Broadcast" version="opset3">
			<data mode="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1493" name="Concat_108866" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
				<port id="2" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1494" name="Reshape_108867" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>12</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>12</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1495" name="/head/final_conv/final_conv.1/InstanceNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>12</dim>
					<dim>160000</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>12</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/final_conv/final_conv.1/InstanceNormalization_output_0">
					<dim>1</dim>
					<dim>12</dim>
					<dim>160000</dim>
				</port>
			</output>
		</layer>
		<layer id="1496" name="/head/final_conv/final_conv.1/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>24</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/head/final_conv/final_conv.1/Shape_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1497" name="/head/final_conv/final_conv.1/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>12</dim>
					<dim>160000</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/final_conv/final_conv.1/Reshape_1_output_0">
					<dim>1</dim>
					<dim>24</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1498" name="onnx::Mul_1892" type="Const" version="opset1">
			<data element_type="f32" shape="24, 1, 1, 1" offset="5088480" size="96" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1892">
					<dim>24</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1499" name="/head/final_conv/final_conv.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>24</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>24</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/final_conv/final_conv.1/Mul_output_0">
					<dim>1</dim>
					<dim>24</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1500" name="onnx::Add_1893" type="Const" version="opset1">
			<data element_type="f32" shape="24, 1, 1, 1" offset="5088576" size="96" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1893">
					<dim>24</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1501" name="/head/final_conv/final_conv.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>24</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>24</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/final_conv/final_conv.1/Add_output_0">
					<dim>1</dim>
					<dim>24</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1502" name="/head/final_conv/final_conv.2/Relu" type="ReLU" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>24</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/head/final_conv/final_conv.2/Relu_output_0">
					<dim>1</dim>
					<dim>24</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1503" name="model.head.final_classifier.weight" type="Const" version="opset1">
			<data element_type="f32" shape="17, 24, 1, 1, 1" offset="5088672" size="1632" />
			<output>
				<port id="0" precision="FP32" names="model.head.final_classifier.weight">
					<dim>17</dim>
					<dim>24</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1504" name="/head/final_classifier/Conv" type="Convolution" version="opset1">
			<data strides="1, 1, 1" dilations="1, 1, 1" pads_begin="0, 0, 0" pads_end="0, 0, 0" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>24</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>17</dim>
					<dim>24</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/head/final_classifier/Conv_output_0">
					<dim>1</dim>
					<dim>17</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1505" name="/Softmax" type="SoftMax" version="opset8">
			<data axis="1" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>17</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Softmax_output_0">
					<dim>1</dim>
					<dim>17</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1506" name="Constant_108880" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1507" name="/ReduceMax" type="ReduceMax" version="opset1">
			<data keep_dims="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>17</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/ReduceMax_output_0">
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1508" name="/Constant" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="5090304" size="4" />
			<output>
				<port id="0" precision="FP32" names="/Constant_output_0" />
			</output>
		</layer>
		<layer id="1509" name="/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/Mul_output_0">
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1510" name="/Round" type="Round" version="opset5">
			<data mode="half_to_even" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Round_output_0">
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1511" name="confidence" type="Convert" version="opset1">
			<data destination_type="u8" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="U8" names="confidence">
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1512" name="Constant_108882" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1513" name="TopK_108883" type="TopK" version="opset11">
			<data axis="1" mode="max" sort="value" index_element_type="i64" stable="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>17</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="3" precision="I64">
					<dim>1</dim>
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1514" name="Constant_108884" type="Const" version="opset1">
			<data element_type="u64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="U64" />
			</output>
		</layer>
		<layer id="1515" name="/ArgMax" type="Squeeze" version="opset1">
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
				<port id="1" precision="U64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/ArgMax_output_0">
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1516" name="labels" type="Convert" version="opset1">
			<data destination_type="u8" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="U8" names="labels">
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</output>
		</layer>
		<layer id="1517" name="labels/sink_port_0" type="Result" version="opset1" output_names="labels">
			<input>
				<port id="0" precision="U8">
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</input>
		</layer>
		<layer id="1518" name="confidence/sink_port_0" type="Result" version="opset1" output_names="confidence">
			<input>
				<port id="0" precision="U8">
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</input>
		</layer>
	</layers>
	<edges>
		<edge from-layer="0" from-port="0" to-layer="898" to-port="0" />
		<edge from-layer="0" from-port="0" to-layer="915" to-port="0" />
		<edge from-layer="1" from-port="0" to-layer="53" to-port="0" />
		<edge from-layer="1" from-port="0" to-layer="36" to-port="0" />
		<edge from-layer="2" from-port="0" to-layer="103" to-port="0" />
		<edge from-layer="2" from-port="0" to-layer="965" to-port="0" />
		<edge from-layer="3" from-port="0" to-layer="141" to-port="0" />
		<edge from-layer="4" from-port="0" to-layer="23" to-port="0" />
		<edge from-layer="5" from-port="0" to-layer="7" to-port="0" />
		<edge from-layer="6" from-port="0" to-layer="7" to-port="1" />
		<edge from-layer="7" from-port="2" to-layer="9" to-port="0" />
		<edge from-layer="8" from-port="0" to-layer="9" to-port="1" />
		<edge from-layer="9" from-port="2" to-layer="13" to-port="0" />
		<edge from-layer="10" from-port="0" to-layer="12" to-port="0" />
		<edge from-layer="11" from-port="0" to-layer="12" to-port="1" />
		<edge from-layer="12" from-port="2" to-layer="13" to-port="1" />
		<edge from-layer="13" from-port="2" to-layer="14" to-port="0" />
		<edge from-layer="14" from-port="1" to-layer="16" to-port="0" />
		<edge from-layer="15" from-port="0" to-layer="16" to-port="1" />
		<edge from-layer="16" from-port="2" to-layer="18" to-port="0" />
		<edge from-layer="17" from-port="0" to-layer="18" to-port="1" />
		<edge from-layer="18" from-port="2" to-layer="22" to-port="0" />
		<edge from-layer="19" from-port="0" to-layer="21" to-port="0" />
		<edge from-layer="20" from-port="0" to-layer="21" to-port="1" />
		<edge from-layer="21" from-port="2" to-layer="22" to-port="1" />
		<edge from-layer="22" from-port="2" to-layer="23" to-port="1" />
		<edge from-layer="23" from-port="2" to-layer="25" to-port="0" />
		<edge from-layer="24" from-port="0" to-layer="25" to-port="1" />
		<edge from-layer="25" from-port="2" to-layer="34" to-port="0" />
		<edge from-layer="26" from-port="0" to-layer="33" to-port="2" />
		<edge from-layer="26" from-port="0" to-layer="32" to-port="0" />
		<edge from-layer="27" from-port="0" to-layer="29" to-port="0" />
		<edge from-layer="28" from-port="0" to-layer="29" to-port="1" />
		<edge from-layer="29" from-port="2" to-layer="33" to-port="1" />
		<edge from-layer="29" from-port="2" to-layer="31" to-port="0" />
		<edge from-layer="30" from-port="0" to-layer="31" to-port="1" />
		<edge from-layer="31" from-port="2" to-layer="32" to-port="1" />
		<edge from-layer="32" from-port="2" to-layer="33" to-port="0" />
		<edge from-layer="33" from-port="3" to-layer="34" to-port="1" />
		<edge from-layer="34" from-port="2" to-layer="174" to-port="0" />
		<edge from-layer="34" from-port="2" to-layer="270" to-port="0" />
		<edge from-layer="34" from-port="2" to-layer="216" to-port="0" />
		<edge from-layer="35" from-port="0" to-layer="263" to-port="0" />
		<edge from-layer="36" from-port="1" to-layer="51" to-port="0" />
		<edge from-layer="36" from-port="1" to-layer="43" to-port="0" />
		<edge from-layer="37" from-port="0" to-layer="43" to-port="1" />
		<edge from-layer="37" from-port="0" to-layer="40" to-port="0" />
		<edge from-layer="38" from-port="0" to-layer="43" to-port="2" />
		<edge from-layer="39" from-port="0" to-layer="41" to-port="0" />
		<edge from-layer="40" from-port="1" to-layer="41" to-port="1" />
		<edge from-layer="41" from-port="2" to-layer="43" to-port="3" />
		<edge from-layer="42" from-port="0" to-layer="43" to-port="4" />
		<edge from-layer="43" from-port="5" to-layer="52" to-port="0" />
		<edge from-layer="44" from-port="0" to-layer="52" to-port="1" />
		<edge from-layer="45" from-port="0" to-layer="48" to-port="0" />
		<edge from-layer="45" from-port="0" to-layer="51" to-port="1" />
		<edge from-layer="46" from-port="0" to-layer="51" to-port="2" />
		<edge from-layer="47" from-port="0" to-layer="49" to-port="0" />
		<edge from-layer="48" from-port="1" to-layer="49" to-port="1" />
		<edge from-layer="49" from-port="2" to-layer="51" to-port="3" />
		<edge from-layer="50" from-port="0" to-layer="51" to-port="4" />
		<edge from-layer="51" from-port="5" to-layer="52" to-port="2" />
		<edge from-layer="52" from-port="3" to-layer="53" to-port="1" />
		<edge from-layer="53" from-port="2" to-layer="58" to-port="0" />
		<edge from-layer="54" from-port="0" to-layer="58" to-port="1" />
		<edge from-layer="55" from-port="0" to-layer="58" to-port="2" />
		<edge from-layer="56" from-port="0" to-layer="58" to-port="3" />
		<edge from-layer="57" from-port="0" to-layer="58" to-port="4" />
		<edge from-layer="58" from-port="5" to-layer="420" to-port="0" />
		<edge from-layer="58" from-port="5" to-layer="63" to-port="0" />
		<edge from-layer="59" from-port="0" to-layer="60" to-port="0" />
		<edge from-layer="60" from-port="1" to-layer="62" to-port="0" />
		<edge from-layer="61" from-port="0" to-layer="62" to-port="1" />
		<edge from-layer="62" from-port="2" to-layer="63" to-port="1" />
		<edge from-layer="63" from-port="2" to-layer="74" to-port="0" />
		<edge from-layer="63" from-port="2" to-layer="67" to-port="0" />
		<edge from-layer="64" from-port="0" to-layer="66" to-port="0" />
		<edge from-layer="64" from-port="0" to-layer="73" to-port="0" />
		<edge from-layer="65" from-port="0" to-layer="72" to-port="0" />
		<edge from-layer="65" from-port="0" to-layer="71" to-port="0" />
		<edge from-layer="66" from-port="1" to-layer="72" to-port="1" />
		<edge from-layer="67" from-port="1" to-layer="68" to-port="0" />
		<edge from-layer="68" from-port="1" to-layer="70" to-port="0" />
		<edge from-layer="69" from-port="0" to-layer="70" to-port="1" />
		<edge from-layer="70" from-port="2" to-layer="71" to-port="1" />
		<edge from-layer="71" from-port="2" to-layer="72" to-port="2" />
		<edge from-layer="72" from-port="3" to-layer="73" to-port="1" />
		<edge from-layer="73" from-port="2" to-layer="74" to-port="1" />
		<edge from-layer="74" from-port="2" to-layer="76" to-port="0" />
		<edge from-layer="75" from-port="0" to-layer="76" to-port="1" />
		<edge from-layer="76" from-port="2" to-layer="97" to-port="0" />
		<edge from-layer="77" from-port="0" to-layer="81" to-port="0" />
		<edge from-layer="78" from-port="0" to-layer="80" to-port="0" />
		<edge from-layer="79" from-port="0" to-layer="80" to-port="1" />
		<edge from-layer="80" from-port="2" to-layer="81" to-port="1" />
		<edge from-layer="81" from-port="2" to-layer="83" to-port="0" />
		<edge from-layer="82" from-port="0" to-layer="83" to-port="1" />
		<edge from-layer="83" from-port="2" to-layer="88" to-port="0" />
		<edge from-layer="84" from-port="0" to-layer="88" to-port="1" />
		<edge from-layer="85" from-port="0" to-layer="88" to-port="2" />
		<edge from-layer="86" from-port="0" to-layer="88" to-port="3" />
		<edge from-layer="87" from-port="0" to-layer="88" to-port="4" />
		<edge from-layer="88" from-port="5" to-layer="90" to-port="0" />
		<edge from-layer="89" from-port="0" to-layer="90" to-port="1" />
		<edge from-layer="90" from-port="2" to-layer="92" to-port="0" />
		<edge from-layer="91" from-port="0" to-layer="92" to-port="1" />
		<edge from-layer="92" from-port="2" to-layer="93" to-port="0" />
		<edge from-layer="93" from-port="1" to-layer="95" to-port="0" />
		<edge from-layer="94" from-port="0" to-layer="95" to-port="1" />
		<edge from-layer="95" from-port="2" to-layer="97" to-port="1" />
		<edge from-layer="95" from-port="3" to-layer="97" to-port="2" />
		<edge from-layer="96" from-port="0" to-layer="97" to-port="3" />
		<edge from-layer="97" from-port="4" to-layer="99" to-port="0" />
		<edge from-layer="98" from-port="0" to-layer="99" to-port="1" />
		<edge from-layer="99" from-port="2" to-layer="101" to-port="0" />
		<edge from-layer="100" from-port="0" to-layer="101" to-port="1" />
		<edge from-layer="101" from-port="2" to-layer="213" to-port="0" />
		<edge from-layer="102" from-port="0" to-layer="103" to-port="1" />
		<edge from-layer="103" from-port="2" to-layer="113" to-port="0" />
		<edge from-layer="103" from-port="2" to-layer="106" to-port="0" />
		<edge from-layer="104" from-port="0" to-layer="967" to-port="1" />
		<edge from-layer="104" from-port="0" to-layer="106" to-port="1" />
		<edge from-layer="105" from-port="0" to-layer="106" to-port="2" />
		<edge from-layer="106" from-port="3" to-layer="116" to-port="1" />
		<edge from-layer="106" from-port="3" to-layer="108" to-port="0" />
		<edge from-layer="107" from-port="0" to-layer="108" to-port="1" />
		<edge from-layer="108" from-port="2" to-layer="140" to-port="0" />
		<edge from-layer="109" from-port="0" to-layer="113" to-port="1" />
		<edge from-layer="110" from-port="0" to-layer="113" to-port="2" />
		<edge from-layer="111" from-port="0" to-layer="113" to-port="3" />
		<edge from-layer="112" from-port="0" to-layer="113" to-port="4" />
		<edge from-layer="113" from-port="5" to-layer="120" to-port="0" />
		<edge from-layer="114" from-port="0" to-layer="117" to-port="0" />
		<edge from-layer="115" from-port="0" to-layer="116" to-port="0" />
		<edge from-layer="116" from-port="2" to-layer="117" to-port="1" />
		<edge from-layer="117" from-port="2" to-layer="119" to-port="0" />
		<edge from-layer="118" from-port="0" to-layer="119" to-port="1" />
		<edge from-layer="119" from-port="2" to-layer="120" to-port="1" />
		<edge from-layer="120" from-port="2" to-layer="122" to-port="0" />
		<edge from-layer="121" from-port="0" to-layer="122" to-port="1" />
		<edge from-layer="122" from-port="2" to-layer="169" to-port="0" />
		<edge from-layer="122" from-port="2" to-layer="133" to-port="0" />
		<edge from-layer="122" from-port="2" to-layer="125" to-port="0" />
		<edge from-layer="123" from-port="0" to-layer="1038" to-port="1" />
		<edge from-layer="123" from-port="0" to-layer="985" to-port="1" />
		<edge from-layer="123" from-port="0" to-layer="125" to-port="1" />
		<edge from-layer="123" from-port="0" to-layer="484" to-port="1" />
		<edge from-layer="123" from-port="0" to-layer="182" to-port="1" />
		<edge from-layer="124" from-port="0" to-layer="125" to-port="2" />
		<edge from-layer="125" from-port="3" to-layer="127" to-port="0" />
		<edge from-layer="125" from-port="3" to-layer="129" to-port="0" />
		<edge from-layer="126" from-port="0" to-layer="127" to-port="1" />
		<edge from-layer="127" from-port="2" to-layer="130" to-port="0" />
		<edge from-layer="128" from-port="0" to-layer="129" to-port="1" />
		<edge from-layer="129" from-port="2" to-layer="130" to-port="1" />
		<edge from-layer="130" from-port="2" to-layer="136" to-port="0" />
		<edge from-layer="131" from-port="0" to-layer="201" to-port="1" />
		<edge from-layer="131" from-port="0" to-layer="133" to-port="1" />
		<edge from-layer="131" from-port="0" to-layer="498" to-port="1" />
		<edge from-layer="131" from-port="0" to-layer="1057" to-port="1" />
		<edge from-layer="131" from-port="0" to-layer="992" to-port="1" />
		<edge from-layer="132" from-port="0" to-layer="133" to-port="2" />
		<edge from-layer="133" from-port="3" to-layer="135" to-port="0" />
		<edge from-layer="133" from-port="3" to-layer="138" to-port="0" />
		<edge from-layer="134" from-port="0" to-layer="135" to-port="1" />
		<edge from-layer="135" from-port="2" to-layer="136" to-port="1" />
		<edge from-layer="136" from-port="2" to-layer="139" to-port="0" />
		<edge from-layer="137" from-port="0" to-layer="138" to-port="1" />
		<edge from-layer="138" from-port="2" to-layer="139" to-port="1" />
		<edge from-layer="139" from-port="2" to-layer="140" to-port="1" />
		<edge from-layer="140" from-port="2" to-layer="144" to-port="0" />
		<edge from-layer="141" from-port="1" to-layer="143" to-port="0" />
		<edge from-layer="142" from-port="0" to-layer="143" to-port="1" />
		<edge from-layer="143" from-port="2" to-layer="1000" to-port="1" />
		<edge from-layer="143" from-port="2" to-layer="144" to-port="1" />
		<edge from-layer="144" from-port="2" to-layer="221" to-port="0" />
		<edge from-layer="144" from-port="2" to-layer="145" to-port="0" />
		<edge from-layer="145" from-port="1" to-layer="147" to-port="0" />
		<edge from-layer="146" from-port="0" to-layer="147" to-port="1" />
		<edge from-layer="147" from-port="2" to-layer="149" to-port="0" />
		<edge from-layer="148" from-port="0" to-layer="149" to-port="1" />
		<edge from-layer="149" from-port="2" to-layer="151" to-port="0" />
		<edge from-layer="150" from-port="0" to-layer="151" to-port="1" />
		<edge from-layer="151" from-port="3" to-layer="221" to-port="1" />
		<edge from-layer="151" from-port="3" to-layer="460" to-port="0" />
		<edge from-layer="151" from-port="3" to-layer="153" to-port="0" />
		<edge from-layer="151" from-port="3" to-layer="158" to-port="0" />
		<edge from-layer="152" from-port="0" to-layer="153" to-port="1" />
		<edge from-layer="153" from-port="2" to-layer="155" to-port="0" />
		<edge from-layer="154" from-port="0" to-layer="155" to-port="1" />
		<edge from-layer="155" from-port="2" to-layer="156" to-port="0" />
		<edge from-layer="156" from-port="1" to-layer="187" to-port="0" />
		<edge from-layer="157" from-port="0" to-layer="158" to-port="1" />
		<edge from-layer="158" from-port="2" to-layer="168" to-port="0" />
		<edge from-layer="159" from-port="0" to-layer="165" to-port="0" />
		<edge from-layer="160" from-port="0" to-layer="162" to-port="0" />
		<edge from-layer="161" from-port="0" to-layer="162" to-port="1" />
		<edge from-layer="162" from-port="2" to-layer="164" to-port="0" />
		<edge from-layer="162" from-port="2" to-layer="167" to-port="1" />
		<edge from-layer="163" from-port="0" to-layer="164" to-port="1" />
		<edge from-layer="164" from-port="2" to-layer="165" to-port="1" />
		<edge from-layer="165" from-port="2" to-layer="167" to-port="0" />
		<edge from-layer="166" from-port="0" to-layer="167" to-port="2" />
		<edge from-layer="167" from-port="3" to-layer="168" to-port="1" />
		<edge from-layer="168" from-port="2" to-layer="169" to-port="1" />
		<edge from-layer="169" from-port="2" to-layer="171" to-port="0" />
		<edge from-layer="169" from-port="2" to-layer="465" to-port="0" />
		<edge from-layer="170" from-port="0" to-layer="171" to-port="1" />
		<edge from-layer="171" from-port="2" to-layer="180" to-port="0" />
		<edge from-layer="172" from-port="0" to-layer="175" to-port="0" />
		<edge from-layer="173" from-port="0" to-layer="174" to-port="1" />
		<edge from-layer="174" from-port="2" to-layer="175" to-port="1" />
		<edge from-layer="175" from-port="2" to-layer="177" to-port="0" />
		<edge from-layer="176" from-port="0" to-layer="177" to-port="1" />
		<edge from-layer="177" from-port="2" to-layer="179" to-port="0" />
		<edge from-layer="178" from-port="0" to-layer="179" to-port="1" />
		<edge from-layer="179" from-port="2" to-layer="180" to-port="1" />
		<edge from-layer="180" from-port="2" to-layer="201" to-port="0" />
		<edge from-layer="180" from-port="2" to-layer="182" to-port="0" />
		<edge from-layer="181" from-port="0" to-layer="182" to-port="2" />
		<edge from-layer="182" from-port="3" to-layer="184" to-port="0" />
		<edge from-layer="183" from-port="0" to-layer="184" to-port="1" />
		<edge from-layer="184" from-port="2" to-layer="186" to-port="0" />
		<edge from-layer="185" from-port="0" to-layer="186" to-port="1" />
		<edge from-layer="186" from-port="2" to-layer="187" to-port="1" />
		<edge from-layer="186" from-port="2" to-layer="234" to-port="0" />
		<edge from-layer="186" from-port="2" to-layer="236" to-port="0" />
		<edge from-layer="187" from-port="2" to-layer="189" to-port="0" />
		<edge from-layer="188" from-port="0" to-layer="189" to-port="1" />
		<edge from-layer="189" from-port="2" to-layer="195" to-port="0" />
		<edge from-layer="190" from-port="0" to-layer="192" to-port="0" />
		<edge from-layer="191" from-port="0" to-layer="192" to-port="1" />
		<edge from-layer="192" from-port="2" to-layer="194" to-port="0" />
		<edge from-layer="193" from-port="0" to-layer="194" to-port="1" />
		<edge from-layer="194" from-port="2" to-layer="492" to-port="1" />
		<edge from-layer="194" from-port="2" to-layer="195" to-port="1" />
		<edge from-layer="195" from-port="2" to-layer="197" to-port="0" />
		<edge from-layer="196" from-port="0" to-layer="197" to-port="1" />
		<edge from-layer="197" from-port="2" to-layer="199" to-port="0" />
		<edge from-layer="198" from-port="0" to-layer="199" to-port="1" />
		<edge from-layer="199" from-port="2" to-layer="208" to-port="0" />
		<edge from-layer="200" from-port="0" to-layer="201" to-port="2" />
		<edge from-layer="201" from-port="3" to-layer="203" to-port="0" />
		<edge from-layer="202" from-port="0" to-layer="203" to-port="1" />
		<edge from-layer="203" from-port="2" to-layer="205" to-port="0" />
		<edge from-layer="204" from-port="0" to-layer="205" to-port="1" />
		<edge from-layer="205" from-port="2" to-layer="207" to-port="0" />
		<edge from-layer="206" from-port="0" to-layer="207" to-port="1" />
		<edge from-layer="207" from-port="2" to-layer="208" to-port="1" />
		<edge from-layer="208" from-port="2" to-layer="210" to-port="0" />
		<edge from-layer="209" from-port="0" to-layer="210" to-port="1" />
		<edge from-layer="210" from-port="2" to-layer="212" to-port="0" />
		<edge from-layer="211" from-port="0" to-layer="212" to-port="1" />
		<edge from-layer="212" from-port="2" to-layer="213" to-port="1" />
		<edge from-layer="213" from-port="2" to-layer="244" to-port="0" />
		<edge from-layer="214" from-port="0" to-layer="217" to-port="0" />
		<edge from-layer="215" from-port="0" to-layer="216" to-port="1" />
		<edge from-layer="216" from-port="2" to-layer="217" to-port="1" />
		<edge from-layer="217" from-port="2" to-layer="219" to-port="0" />
		<edge from-layer="218" from-port="0" to-layer="219" to-port="1" />
		<edge from-layer="219" from-port="2" to-layer="220" to-port="0" />
		<edge from-layer="220" from-port="1" to-layer="232" to-port="0" />
		<edge from-layer="221" from-port="2" to-layer="222" to-port="0" />
		<edge from-layer="222" from-port="1" to-layer="229" to-port="0" />
		<edge from-layer="222" from-port="1" to-layer="226" to-port="0" />
		<edge from-layer="223" from-port="0" to-layer="228" to-port="0" />
		<edge from-layer="224" from-port="0" to-layer="227" to-port="0" />
		<edge from-layer="225" from-port="0" to-layer="226" to-port="1" />
		<edge from-layer="225" from-port="0" to-layer="1081" to-port="1" />
		<edge from-layer="226" from-port="2" to-layer="265" to-port="0" />
		<edge from-layer="226" from-port="2" to-layer="227" to-port="1" />
		<edge from-layer="226" from-port="2" to-layer="560" to-port="0" />
		<edge from-layer="227" from-port="2" to-layer="228" to-port="1" />
		<edge from-layer="228" from-port="2" to-layer="229" to-port="1" />
		<edge from-layer="229" from-port="2" to-layer="527" to-port="0" />
		<edge from-layer="229" from-port="2" to-layer="231" to-port="0" />
		<edge from-layer="230" from-port="0" to-layer="231" to-port="1" />
		<edge from-layer="231" from-port="2" to-layer="232" to-port="1" />
		<edge from-layer="232" from-port="2" to-layer="239" to-port="0" />
		<edge from-layer="233" from-port="0" to-layer="234" to-port="1" />
		<edge from-layer="234" from-port="2" to-layer="237" to-port="0" />
		<edge from-layer="235" from-port="0" to-layer="236" to-port="1" />
		<edge from-layer="236" from-port="2" to-layer="237" to-port="1" />
		<edge from-layer="237" from-port="2" to-layer="238" to-port="0" />
		<edge from-layer="238" from-port="1" to-layer="239" to-port="1" />
		<edge from-layer="239" from-port="2" to-layer="241" to-port="0" />
		<edge from-layer="240" from-port="0" to-layer="241" to-port="1" />
		<edge from-layer="241" from-port="2" to-layer="243" to-port="0" />
		<edge from-layer="242" from-port="0" to-layer="243" to-port="1" />
		<edge from-layer="243" from-port="2" to-layer="244" to-port="1" />
		<edge from-layer="244" from-port="2" to-layer="246" to-port="0" />
		<edge from-layer="245" from-port="0" to-layer="246" to-port="1" />
		<edge from-layer="245" from-port="0" to-layer="541" to-port="1" />
		<edge from-layer="245" from-port="0" to-layer="1100" to-port="1" />
		<edge from-layer="246" from-port="2" to-layer="248" to-port="0" />
		<edge from-layer="247" from-port="0" to-layer="248" to-port="1" />
		<edge from-layer="248" from-port="2" to-layer="250" to-port="0" />
		<edge from-layer="249" from-port="0" to-layer="250" to-port="1" />
		<edge from-layer="250" from-port="2" to-layer="252" to-port="0" />
		<edge from-layer="251" from-port="0" to-layer="252" to-port="1" />
		<edge from-layer="252" from-port="2" to-layer="257" to-port="0" />
		<edge from-layer="253" from-port="0" to-layer="257" to-port="1" />
		<edge from-layer="254" from-port="0" to-layer="257" to-port="2" />
		<edge from-layer="255" from-port="0" to-layer="257" to-port="3" />
		<edge from-layer="256" from-port="0" to-layer="257" to-port="4" />
		<edge from-layer="257" from-port="5" to-layer="262" to-port="0" />
		<edge from-layer="258" from-port="0" to-layer="259" to-port="0" />
		<edge from-layer="259" from-port="1" to-layer="261" to-port="0" />
		<edge from-layer="260" from-port="0" to-layer="261" to-port="1" />
		<edge from-layer="261" from-port="2" to-layer="262" to-port="1" />
		<edge from-layer="262" from-port="2" to-layer="263" to-port="1" />
		<edge from-layer="263" from-port="2" to-layer="269" to-port="0" />
		<edge from-layer="264" from-port="0" to-layer="265" to-port="1" />
		<edge from-layer="265" from-port="2" to-layer="267" to-port="0" />
		<edge from-layer="266" from-port="0" to-layer="267" to-port="1" />
		<edge from-layer="267" from-port="2" to-layer="268" to-port="0" />
		<edge from-layer="268" from-port="1" to-layer="269" to-port="1" />
		<edge from-layer="269" from-port="2" to-layer="270" to-port="1" />
		<edge from-layer="270" from-port="2" to-layer="275" to-port="0" />
		<edge from-layer="271" from-port="0" to-layer="274" to-port="0" />
		<edge from-layer="272" from-port="0" to-layer="274" to-port="1" />
		<edge from-layer="273" from-port="0" to-layer="274" to-port="2" />
		<edge from-layer="274" from-port="3" to-layer="275" to-port="1" />
		<edge from-layer="275" from-port="2" to-layer="277" to-port="0" />
		<edge from-layer="276" from-port="0" to-layer="277" to-port="1" />
		<edge from-layer="277" from-port="2" to-layer="279" to-port="0" />
		<edge from-layer="278" from-port="0" to-layer="279" to-port="1" />
		<edge from-layer="279" from-port="2" to-layer="286" to-port="0" />
		<edge from-layer="279" from-port="2" to-layer="305" to-port="0" />
		<edge from-layer="280" from-port="0" to-layer="304" to-port="0" />
		<edge from-layer="281" from-port="0" to-layer="292" to-port="0" />
		<edge from-layer="282" from-port="0" to-layer="286" to-port="1" />
		<edge from-layer="283" from-port="0" to-layer="286" to-port="2" />
		<edge from-layer="284" from-port="0" to-layer="286" to-port="3" />
		<edge from-layer="285" from-port="0" to-layer="286" to-port="4" />
		<edge from-layer="286" from-port="5" to-layer="291" to-port="0" />
		<edge from-layer="287" from-port="0" to-layer="288" to-port="0" />
		<edge from-layer="288" from-port="1" to-layer="290" to-port="0" />
		<edge from-layer="289" from-port="0" to-layer="290" to-port="1" />
		<edge from-layer="290" from-port="2" to-layer="291" to-port="1" />
		<edge from-layer="291" from-port="2" to-layer="292" to-port="1" />
		<edge from-layer="292" from-port="2" to-layer="293" to-port="0" />
		<edge from-layer="293" from-port="1" to-layer="298" to-port="0" />
		<edge from-layer="294" from-port="0" to-layer="298" to-port="1" />
		<edge from-layer="295" from-port="0" to-layer="298" to-port="2" />
		<edge from-layer="296" from-port="0" to-layer="298" to-port="3" />
		<edge from-layer="297" from-port="0" to-layer="298" to-port="4" />
		<edge from-layer="298" from-port="5" to-layer="303" to-port="0" />
		<edge from-layer="299" from-port="0" to-layer="300" to-port="0" />
		<edge from-layer="300" from-port="1" to-layer="302" to-port="0" />
		<edge from-layer="301" from-port="0" to-layer="302" to-port="1" />
		<edge from-layer="302" from-port="2" to-layer="303" to-port="1" />
		<edge from-layer="303" from-port="2" to-layer="304" to-port="1" />
		<edge from-layer="304" from-port="2" to-layer="305" to-port="1" />
		<edge from-layer="305" from-port="2" to-layer="310" to-port="0" />
		<edge from-layer="306" from-port="0" to-layer="309" to-port="0" />
		<edge from-layer="307" from-port="0" to-layer="309" to-port="1" />
		<edge from-layer="308" from-port="0" to-layer="309" to-port="2" />
		<edge from-layer="309" from-port="3" to-layer="310" to-port="1" />
		<edge from-layer="310" from-port="2" to-layer="312" to-port="0" />
		<edge from-layer="311" from-port="0" to-layer="312" to-port="1" />
		<edge from-layer="312" from-port="2" to-layer="314" to-port="0" />
		<edge from-layer="313" from-port="0" to-layer="314" to-port="1" />
		<edge from-layer="314" from-port="2" to-layer="316" to-port="0" />
		<edge from-layer="315" from-port="0" to-layer="316" to-port="1" />
		<edge from-layer="316" from-port="2" to-layer="318" to-port="0" />
		<edge from-layer="317" from-port="0" to-layer="318" to-port="1" />
		<edge from-layer="318" from-port="2" to-layer="401" to-port="0" />
		<edge from-layer="318" from-port="2" to-layer="323" to-port="0" />
		<edge from-layer="319" from-port="0" to-layer="323" to-port="1" />
		<edge from-layer="320" from-port="0" to-layer="323" to-port="2" />
		<edge from-layer="321" from-port="0" to-layer="323" to-port="3" />
		<edge from-layer="322" from-port="0" to-layer="323" to-port="4" />
		<edge from-layer="323" from-port="5" to-layer="328" to-port="0" />
		<edge from-layer="324" from-port="0" to-layer="325" to-port="0" />
		<edge from-layer="325" from-port="1" to-layer="327" to-port="0" />
		<edge from-layer="326" from-port="0" to-layer="327" to-port="1" />
		<edge from-layer="327" from-port="2" to-layer="328" to-port="1" />
		<edge from-layer="328" from-port="2" to-layer="353" to-port="0" />
		<edge from-layer="328" from-port="2" to-layer="330" to-port="0" />
		<edge from-layer="329" from-port="0" to-layer="330" to-port="1" />
		<edge from-layer="330" from-port="2" to-layer="332" to-port="0" />
		<edge from-layer="331" from-port="0" to-layer="332" to-port="1" />
		<edge from-layer="332" from-port="2" to-layer="343" to-port="0" />
		<edge from-layer="332" from-port="2" to-layer="336" to-port="0" />
		<edge from-layer="333" from-port="0" to-layer="342" to-port="0" />
		<edge from-layer="333" from-port="0" to-layer="335" to-port="0" />
		<edge from-layer="334" from-port="0" to-layer="340" to-port="0" />
		<edge from-layer="334" from-port="0" to-layer="341" to-port="0" />
		<edge from-layer="335" from-port="1" to-layer="341" to-port="1" />
		<edge from-layer="336" from-port="1" to-layer="337" to-port="0" />
		<edge from-layer="337" from-port="1" to-layer="348" to-port="0" />
		<edge from-layer="337" from-port="1" to-layer="339" to-port="0" />
		<edge from-layer="338" from-port="0" to-layer="339" to-port="1" />
		<edge from-layer="339" from-port="2" to-layer="340" to-port="1" />
		<edge from-layer="340" from-port="2" to-layer="341" to-port="2" />
		<edge from-layer="341" from-port="3" to-layer="342" to-port="1" />
		<edge from-layer="342" from-port="2" to-layer="343" to-port="1" />
		<edge from-layer="343" from-port="2" to-layer="352" to-port="0" />
		<edge from-layer="344" from-port="0" to-layer="346" to-port="0" />
		<edge from-layer="344" from-port="0" to-layer="351" to-port="0" />
		<edge from-layer="345" from-port="0" to-layer="349" to-port="0" />
		<edge from-layer="345" from-port="0" to-layer="350" to-port="0" />
		<edge from-layer="346" from-port="1" to-layer="350" to-port="1" />
		<edge from-layer="347" from-port="0" to-layer="348" to-port="1" />
		<edge from-layer="348" from-port="2" to-layer="349" to-port="1" />
		<edge from-layer="349" from-port="2" to-layer="350" to-port="2" />
		<edge from-layer="350" from-port="3" to-layer="351" to-port="1" />
		<edge from-layer="351" from-port="2" to-layer="352" to-port="1" />
		<edge from-layer="352" from-port="2" to-layer="354" to-port="0" />
		<edge from-layer="353" from-port="1" to-layer="354" to-port="1" />
		<edge from-layer="354" from-port="2" to-layer="356" to-port="0" />
		<edge from-layer="355" from-port="0" to-layer="356" to-port="1" />
		<edge from-layer="356" from-port="2" to-layer="358" to-port="0" />
		<edge from-layer="357" from-port="0" to-layer="358" to-port="1" />
		<edge from-layer="358" from-port="2" to-layer="359" to-port="0" />
		<edge from-layer="359" from-port="1" to-layer="364" to-port="0" />
		<edge from-layer="360" from-port="0" to-layer="364" to-port="1" />
		<edge from-layer="361" from-port="0" to-layer="364" to-port="2" />
		<edge from-layer="362" from-port="0" to-layer="364" to-port="3" />
		<edge from-layer="363" from-port="0" to-layer="364" to-port="4" />
		<edge from-layer="364" from-port="5" to-layer="369" to-port="0" />
		<edge from-layer="365" from-port="0" to-layer="366" to-port="0" />
		<edge from-layer="366" from-port="1" to-layer="368" to-port="0" />
		<edge from-layer="367" from-port="0" to-layer="368" to-port="1" />
		<edge from-layer="368" from-port="2" to-layer="369" to-port="1" />
		<edge from-layer="369" from-port="2" to-layer="394" to-port="0" />
		<edge from-layer="369" from-port="2" to-layer="371" to-port="0" />
		<edge from-layer="370" from-port="0" to-layer="371" to-port="1" />
		<edge from-layer="371" from-port="2" to-layer="373" to-port="0" />
		<edge from-layer="372" from-port="0" to-layer="373" to-port="1" />
		<edge from-layer="373" from-port="2" to-layer="377" to-port="0" />
		<edge from-layer="373" from-port="2" to-layer="384" to-port="0" />
		<edge from-layer="374" from-port="0" to-layer="383" to-port="0" />
		<edge from-layer="374" from-port="0" to-layer="376" to-port="0" />
		<edge from-layer="375" from-port="0" to-layer="381" to-port="0" />
		<edge from-layer="375" from-port="0" to-layer="382" to-port="0" />
		<edge from-layer="376" from-port="1" to-layer="382" to-port="1" />
		<edge from-layer="377" from-port="1" to-layer="378" to-port="0" />
		<edge from-layer="378" from-port="1" to-layer="380" to-port="0" />
		<edge from-layer="378" from-port="1" to-layer="389" to-port="0" />
		<edge from-layer="379" from-port="0" to-layer="380" to-port="1" />
		<edge from-layer="380" from-port="2" to-layer="381" to-port="1" />
		<edge from-layer="381" from-port="2" to-layer="382" to-port="2" />
		<edge from-layer="382" from-port="3" to-layer="383" to-port="1" />
		<edge from-layer="383" from-port="2" to-layer="384" to-port="1" />
		<edge from-layer="384" from-port="2" to-layer="393" to-port="0" />
		<edge from-layer="385" from-port="0" to-layer="392" to-port="0" />
		<edge from-layer="385" from-port="0" to-layer="387" to-port="0" />
		<edge from-layer="386" from-port="0" to-layer="391" to-port="0" />
		<edge from-layer="386" from-port="0" to-layer="390" to-port="0" />
		<edge from-layer="387" from-port="1" to-layer="391" to-port="1" />
		<edge from-layer="388" from-port="0" to-layer="389" to-port="1" />
		<edge from-layer="389" from-port="2" to-layer="390" to-port="1" />
		<edge from-layer="390" from-port="2" to-layer="391" to-port="2" />
		<edge from-layer="391" from-port="3" to-layer="392" to-port="1" />
		<edge from-layer="392" from-port="2" to-layer="393" to-port="1" />
		<edge from-layer="393" from-port="2" to-layer="395" to-port="0" />
		<edge from-layer="394" from-port="1" to-layer="395" to-port="1" />
		<edge from-layer="395" from-port="2" to-layer="397" to-port="0" />
		<edge from-layer="396" from-port="0" to-layer="397" to-port="1" />
		<edge from-layer="397" from-port="2" to-layer="399" to-port="0" />
		<edge from-layer="398" from-port="0" to-layer="399" to-port="1" />
		<edge from-layer="399" from-port="2" to-layer="400" to-port="0" />
		<edge from-layer="400" from-port="1" to-layer="401" to-port="1" />
		<edge from-layer="401" from-port="2" to-layer="412" to-port="0" />
		<edge from-layer="401" from-port="2" to-layer="402" to-port="0" />
		<edge from-layer="402" from-port="1" to-layer="409" to-port="0" />
		<edge from-layer="403" from-port="0" to-layer="409" to-port="1" />
		<edge from-layer="403" from-port="0" to-layer="406" to-port="0" />
		<edge from-layer="404" from-port="0" to-layer="409" to-port="2" />
		<edge from-layer="405" from-port="0" to-layer="407" to-port="0" />
		<edge from-layer="406" from-port="1" to-layer="407" to-port="1" />
		<edge from-layer="407" from-port="2" to-layer="409" to-port="3" />
		<edge from-layer="408" from-port="0" to-layer="409" to-port="4" />
		<edge from-layer="409" from-port="5" to-layer="411" to-port="0" />
		<edge from-layer="410" from-port="0" to-layer="411" to-port="1" />
		<edge from-layer="411" from-port="2" to-layer="412" to-port="1" />
		<edge from-layer="412" from-port="2" to-layer="414" to-port="0" />
		<edge from-layer="413" from-port="0" to-layer="414" to-port="1" />
		<edge from-layer="414" from-port="2" to-layer="565" to-port="0" />
		<edge from-layer="414" from-port="2" to-layer="516" to-port="0" />
		<edge from-layer="414" from-port="2" to-layer="471" to-port="0" />
		<edge from-layer="415" from-port="0" to-layer="558" to-port="0" />
		<edge from-layer="416" from-port="0" to-layer="417" to-port="0" />
		<edge from-layer="417" from-port="1" to-layer="419" to-port="0" />
		<edge from-layer="418" from-port="0" to-layer="419" to-port="1" />
		<edge from-layer="419" from-port="2" to-layer="420" to-port="1" />
		<edge from-layer="420" from-port="2" to-layer="431" to-port="0" />
		<edge from-layer="420" from-port="2" to-layer="424" to-port="0" />
		<edge from-layer="421" from-port="0" to-layer="423" to-port="0" />
		<edge from-layer="421" from-port="0" to-layer="430" to-port="0" />
		<edge from-layer="422" from-port="0" to-layer="429" to-port="0" />
		<edge from-layer="422" from-port="0" to-layer="428" to-port="0" />
		<edge from-layer="423" from-port="1" to-layer="429" to-port="1" />
		<edge from-layer="424" from-port="1" to-layer="425" to-port="0" />
		<edge from-layer="425" from-port="1" to-layer="427" to-port="0" />
		<edge from-layer="426" from-port="0" to-layer="427" to-port="1" />
		<edge from-layer="427" from-port="2" to-layer="428" to-port="1" />
		<edge from-layer="428" from-port="2" to-layer="429" to-port="2" />
		<edge from-layer="429" from-port="3" to-layer="430" to-port="1" />
		<edge from-layer="430" from-port="2" to-layer="431" to-port="1" />
		<edge from-layer="431" from-port="2" to-layer="433" to-port="0" />
		<edge from-layer="432" from-port="0" to-layer="433" to-port="1" />
		<edge from-layer="433" from-port="2" to-layer="454" to-port="0" />
		<edge from-layer="434" from-port="0" to-layer="438" to-port="0" />
		<edge from-layer="435" from-port="0" to-layer="437" to-port="0" />
		<edge from-layer="436" from-port="0" to-layer="437" to-port="1" />
		<edge from-layer="437" from-port="2" to-layer="438" to-port="1" />
		<edge from-layer="438" from-port="2" to-layer="440" to-port="0" />
		<edge from-layer="439" from-port="0" to-layer="440" to-port="1" />
		<edge from-layer="440" from-port="2" to-layer="445" to-port="0" />
		<edge from-layer="441" from-port="0" to-layer="445" to-port="1" />
		<edge from-layer="442" from-port="0" to-layer="445" to-port="2" />
		<edge from-layer="443" from-port="0" to-layer="445" to-port="3" />
		<edge from-layer="444" from-port="0" to-layer="445" to-port="4" />
		<edge from-layer="445" from-port="5" to-layer="447" to-port="0" />
		<edge from-layer="446" from-port="0" to-layer="447" to-port="1" />
		<edge from-layer="447" from-port="2" to-layer="449" to-port="0" />
		<edge from-layer="448" from-port="0" to-layer="449" to-port="1" />
		<edge from-layer="449" from-port="2" to-layer="450" to-port="0" />
		<edge from-layer="450" from-port="1" to-layer="452" to-port="0" />
		<edge from-layer="451" from-port="0" to-layer="452" to-port="1" />
		<edge from-layer="452" from-port="2" to-layer="454" to-port="1" />
		<edge from-layer="452" from-port="3" to-layer="454" to-port="2" />
		<edge from-layer="453" from-port="0" to-layer="454" to-port="3" />
		<edge from-layer="454" from-port="4" to-layer="456" to-port="0" />
		<edge from-layer="455" from-port="0" to-layer="456" to-port="1" />
		<edge from-layer="456" from-port="2" to-layer="458" to-port="0" />
		<edge from-layer="457" from-port="0" to-layer="458" to-port="1" />
		<edge from-layer="458" from-port="2" to-layer="510" to-port="0" />
		<edge from-layer="459" from-port="0" to-layer="460" to-port="1" />
		<edge from-layer="460" from-port="2" to-layer="462" to-port="0" />
		<edge from-layer="461" from-port="0" to-layer="462" to-port="1" />
		<edge from-layer="462" from-port="2" to-layer="463" to-port="0" />
		<edge from-layer="463" from-port="1" to-layer="489" to-port="0" />
		<edge from-layer="464" from-port="0" to-layer="465" to-port="1" />
		<edge from-layer="465" from-port="2" to-layer="482" to-port="0" />
		<edge from-layer="466" from-port="0" to-layer="477" to-port="0" />
		<edge from-layer="467" from-port="0" to-layer="471" to-port="1" />
		<edge from-layer="468" from-port="0" to-layer="471" to-port="2" />
		<edge from-layer="469" from-port="0" to-layer="471" to-port="3" />
		<edge from-layer="470" from-port="0" to-layer="471" to-port="4" />
		<edge from-layer="471" from-port="5" to-layer="476" to-port="0" />
		<edge from-layer="472" from-port="0" to-layer="473" to-port="0" />
		<edge from-layer="473" from-port="1" to-layer="475" to-port="0" />
		<edge from-layer="474" from-port="0" to-layer="475" to-port="1" />
		<edge from-layer="475" from-port="2" to-layer="476" to-port="1" />
		<edge from-layer="476" from-port="2" to-layer="477" to-port="1" />
		<edge from-layer="477" from-port="2" to-layer="479" to-port="0" />
		<edge from-layer="478" from-port="0" to-layer="479" to-port="1" />
		<edge from-layer="479" from-port="2" to-layer="481" to-port="0" />
		<edge from-layer="480" from-port="0" to-layer="481" to-port="1" />
		<edge from-layer="481" from-port="2" to-layer="482" to-port="1" />
		<edge from-layer="482" from-port="2" to-layer="498" to-port="0" />
		<edge from-layer="482" from-port="2" to-layer="484" to-port="0" />
		<edge from-layer="483" from-port="0" to-layer="484" to-port="2" />
		<edge from-layer="484" from-port="3" to-layer="486" to-port="0" />
		<edge from-layer="485" from-port="0" to-layer="486" to-port="1" />
		<edge from-layer="486" from-port="2" to-layer="488" to-port="0" />
		<edge from-layer="487" from-port="0" to-layer="488" to-port="1" />
		<edge from-layer="488" from-port="2" to-layer="532" to-port="0" />
		<edge from-layer="488" from-port="2" to-layer="530" to-port="0" />
		<edge from-layer="488" from-port="2" to-layer="489" to-port="1" />
		<edge from-layer="489" from-port="2" to-layer="491" to-port="0" />
		<edge from-layer="490" from-port="0" to-layer="491" to-port="1" />
		<edge from-layer="491" from-port="2" to-layer="492" to-port="0" />
		<edge from-layer="492" from-port="2" to-layer="494" to-port="0" />
		<edge from-layer="493" from-port="0" to-layer="494" to-port="1" />
		<edge from-layer="494" from-port="2" to-layer="496" to-port="0" />
		<edge from-layer="495" from-port="0" to-layer="496" to-port="1" />
		<edge from-layer="496" from-port="2" to-layer="505" to-port="0" />
		<edge from-layer="497" from-port="0" to-layer="498" to-port="2" />
		<edge from-layer="498" from-port="3" to-layer="500" to-port="0" />
		<edge from-layer="499" from-port="0" to-layer="500" to-port="1" />
		<edge from-layer="500" from-port="2" to-layer="502" to-port="0" />
		<edge from-layer="501" from-port="0" to-layer="502" to-port="1" />
		<edge from-layer="502" from-port="2" to-layer="504" to-port="0" />
		<edge from-layer="503" from-port="0" to-layer="504" to-port="1" />
		<edge from-layer="504" from-port="2" to-layer="505" to-port="1" />
		<edge from-layer="505" from-port="2" to-layer="507" to-port="0" />
		<edge from-layer="506" from-port="0" to-layer="507" to-port="1" />
		<edge from-layer="507" from-port="2" to-layer="509" to-port="0" />
		<edge from-layer="508" from-port="0" to-layer="509" to-port="1" />
		<edge from-layer="509" from-port="2" to-layer="510" to-port="1" />
		<edge from-layer="510" from-port="2" to-layer="540" to-port="0" />
		<edge from-layer="511" from-port="0" to-layer="522" to-port="0" />
		<edge from-layer="512" from-port="0" to-layer="516" to-port="1" />
		<edge from-layer="513" from-port="0" to-layer="516" to-port="2" />
		<edge from-layer="514" from-port="0" to-layer="516" to-port="3" />
		<edge from-layer="515" from-port="0" to-layer="516" to-port="4" />
		<edge from-layer="516" from-port="5" to-layer="521" to-port="0" />
		<edge from-layer="517" from-port="0" to-layer="518" to-port="0" />
		<edge from-layer="518" from-port="1" to-layer="520" to-port="0" />
		<edge from-layer="519" from-port="0" to-layer="520" to-port="1" />
		<edge from-layer="520" from-port="2" to-layer="521" to-port="1" />
		<edge from-layer="521" from-port="2" to-layer="522" to-port="1" />
		<edge from-layer="522" from-port="2" to-layer="524" to-port="0" />
		<edge from-layer="523" from-port="0" to-layer="524" to-port="1" />
		<edge from-layer="524" from-port="2" to-layer="525" to-port="0" />
		<edge from-layer="525" from-port="1" to-layer="528" to-port="0" />
		<edge from-layer="526" from-port="0" to-layer="527" to-port="1" />
		<edge from-layer="527" from-port="2" to-layer="528" to-port="1" />
		<edge from-layer="528" from-port="2" to-layer="535" to-port="0" />
		<edge from-layer="529" from-port="0" to-layer="530" to-port="1" />
		<edge from-layer="530" from-port="2" to-layer="533" to-port="0" />
		<edge from-layer="531" from-port="0" to-layer="532" to-port="1" />
		<edge from-layer="532" from-port="2" to-layer="533" to-port="1" />
		<edge from-layer="533" from-port="2" to-layer="534" to-port="0" />
		<edge from-layer="534" from-port="1" to-layer="535" to-port="1" />
		<edge from-layer="535" from-port="2" to-layer="537" to-port="0" />
		<edge from-layer="536" from-port="0" to-layer="537" to-port="1" />
		<edge from-layer="537" from-port="2" to-layer="539" to-port="0" />
		<edge from-layer="538" from-port="0" to-layer="539" to-port="1" />
		<edge from-layer="539" from-port="2" to-layer="540" to-port="1" />
		<edge from-layer="540" from-port="2" to-layer="541" to-port="0" />
		<edge from-layer="541" from-port="2" to-layer="543" to-port="0" />
		<edge from-layer="542" from-port="0" to-layer="543" to-port="1" />
		<edge from-layer="543" from-port="2" to-layer="545" to-port="0" />
		<edge from-layer="544" from-port="0" to-layer="545" to-port="1" />
		<edge from-layer="545" from-port="2" to-layer="547" to-port="0" />
		<edge from-layer="546" from-port="0" to-layer="547" to-port="1" />
		<edge from-layer="547" from-port="2" to-layer="552" to-port="0" />
		<edge from-layer="548" from-port="0" to-layer="552" to-port="1" />
		<edge from-layer="549" from-port="0" to-layer="552" to-port="2" />
		<edge from-layer="550" from-port="0" to-layer="552" to-port="3" />
		<edge from-layer="551" from-port="0" to-layer="552" to-port="4" />
		<edge from-layer="552" from-port="5" to-layer="557" to-port="0" />
		<edge from-layer="553" from-port="0" to-layer="554" to-port="0" />
		<edge from-layer="554" from-port="1" to-layer="556" to-port="0" />
		<edge from-layer="555" from-port="0" to-layer="556" to-port="1" />
		<edge from-layer="556" from-port="2" to-layer="557" to-port="1" />
		<edge from-layer="557" from-port="2" to-layer="558" to-port="1" />
		<edge from-layer="558" from-port="2" to-layer="564" to-port="0" />
		<edge from-layer="559" from-port="0" to-layer="560" to-port="1" />
		<edge from-layer="560" from-port="2" to-layer="562" to-port="0" />
		<edge from-layer="561" from-port="0" to-layer="562" to-port="1" />
		<edge from-layer="562" from-port="2" to-layer="563" to-port="0" />
		<edge from-layer="563" from-port="1" to-layer="564" to-port="1" />
		<edge from-layer="564" from-port="2" to-layer="565" to-port="1" />
		<edge from-layer="565" from-port="2" to-layer="570" to-port="0" />
		<edge from-layer="566" from-port="0" to-layer="569" to-port="0" />
		<edge from-layer="567" from-port="0" to-layer="569" to-port="1" />
		<edge from-layer="568" from-port="0" to-layer="569" to-port="2" />
		<edge from-layer="569" from-port="3" to-layer="570" to-port="1" />
		<edge from-layer="570" from-port="2" to-layer="572" to-port="0" />
		<edge from-layer="571" from-port="0" to-layer="572" to-port="1" />
		<edge from-layer="572" from-port="2" to-layer="574" to-port="0" />
		<edge from-layer="573" from-port="0" to-layer="574" to-port="1" />
		<edge from-layer="574" from-port="2" to-layer="600" to-port="0" />
		<edge from-layer="574" from-port="2" to-layer="581" to-port="0" />
		<edge from-layer="575" from-port="0" to-layer="599" to-port="0" />
		<edge from-layer="576" from-port="0" to-layer="587" to-port="0" />
		<edge from-layer="577" from-port="0" to-layer="581" to-port="1" />
		<edge from-layer="578" from-port="0" to-layer="581" to-port="2" />
		<edge from-layer="579" from-port="0" to-layer="581" to-port="3" />
		<edge from-layer="580" from-port="0" to-layer="581" to-port="4" />
		<edge from-layer="581" from-port="5" to-layer="586" to-port="0" />
		<edge from-layer="582" from-port="0" to-layer="583" to-port="0" />
		<edge from-layer="583" from-port="1" to-layer="585" to-port="0" />
		<edge from-layer="584" from-port="0" to-layer="585" to-port="1" />
		<edge from-layer="585" from-port="2" to-layer="586" to-port="1" />
		<edge from-layer="586" from-port="2" to-layer="587" to-port="1" />
		<edge from-layer="587" from-port="2" to-layer="588" to-port="0" />
		<edge from-layer="588" from-port="1" to-layer="593" to-port="0" />
		<edge from-layer="589" from-port="0" to-layer="593" to-port="1" />
		<edge from-layer="590" from-port="0" to-layer="593" to-port="2" />
		<edge from-layer="591" from-port="0" to-layer="593" to-port="3" />
		<edge from-layer="592" from-port="0" to-layer="593" to-port="4" />
		<edge from-layer="593" from-port="5" to-layer="598" to-port="0" />
		<edge from-layer="594" from-port="0" to-layer="595" to-port="0" />
		<edge from-layer="595" from-port="1" to-layer="597" to-port="0" />
		<edge from-layer="596" from-port="0" to-layer="597" to-port="1" />
		<edge from-layer="597" from-port="2" to-layer="598" to-port="1" />
		<edge from-layer="598" from-port="2" to-layer="599" to-port="1" />
		<edge from-layer="599" from-port="2" to-layer="600" to-port="1" />
		<edge from-layer="600" from-port="2" to-layer="605" to-port="0" />
		<edge from-layer="601" from-port="0" to-layer="604" to-port="0" />
		<edge from-layer="602" from-port="0" to-layer="604" to-port="1" />
		<edge from-layer="603" from-port="0" to-layer="604" to-port="2" />
		<edge from-layer="604" from-port="3" to-layer="605" to-port="1" />
		<edge from-layer="605" from-port="2" to-layer="607" to-port="0" />
		<edge from-layer="606" from-port="0" to-layer="607" to-port="1" />
		<edge from-layer="607" from-port="2" to-layer="609" to-port="0" />
		<edge from-layer="608" from-port="0" to-layer="609" to-port="1" />
		<edge from-layer="609" from-port="2" to-layer="611" to-port="0" />
		<edge from-layer="610" from-port="0" to-layer="611" to-port="1" />
		<edge from-layer="611" from-port="2" to-layer="613" to-port="0" />
		<edge from-layer="612" from-port="0" to-layer="613" to-port="1" />
		<edge from-layer="613" from-port="2" to-layer="618" to-port="0" />
		<edge from-layer="613" from-port="2" to-layer="696" to-port="0" />
		<edge from-layer="614" from-port="0" to-layer="618" to-port="1" />
		<edge from-layer="615" from-port="0" to-layer="618" to-port="2" />
		<edge from-layer="616" from-port="0" to-layer="618" to-port="3" />
		<edge from-layer="617" from-port="0" to-layer="618" to-port="4" />
		<edge from-layer="618" from-port="5" to-layer="623" to-port="0" />
		<edge from-layer="619" from-port="0" to-layer="620" to-port="0" />
		<edge from-layer="620" from-port="1" to-layer="622" to-port="0" />
		<edge from-layer="621" from-port="0" to-layer="622" to-port="1" />
		<edge from-layer="622" from-port="2" to-layer="623" to-port="1" />
		<edge from-layer="623" from-port="2" to-layer="625" to-port="0" />
		<edge from-layer="623" from-port="2" to-layer="648" to-port="0" />
		<edge from-layer="624" from-port="0" to-layer="625" to-port="1" />
		<edge from-layer="625" from-port="2" to-layer="627" to-port="0" />
		<edge from-layer="626" from-port="0" to-layer="627" to-port="1" />
		<edge from-layer="627" from-port="2" to-layer="638" to-port="0" />
		<edge from-layer="627" from-port="2" to-layer="631" to-port="0" />
		<edge from-layer="628" from-port="0" to-layer="637" to-port="0" />
		<edge from-layer="628" from-port="0" to-layer="630" to-port="0" />
		<edge from-layer="629" from-port="0" to-layer="636" to-port="0" />
		<edge from-layer="629" from-port="0" to-layer="635" to-port="0" />
		<edge from-layer="630" from-port="1" to-layer="636" to-port="1" />
		<edge from-layer="631" from-port="1" to-layer="632" to-port="0" />
		<edge from-layer="632" from-port="1" to-layer="634" to-port="0" />
		<edge from-layer="632" from-port="1" to-layer="643" to-port="0" />
		<edge from-layer="633" from-port="0" to-layer="634" to-port="1" />
		<edge from-layer="634" from-port="2" to-layer="635" to-port="1" />
		<edge from-layer="635" from-port="2" to-layer="636" to-port="2" />
		<edge from-layer="636" from-port="3" to-layer="637" to-port="1" />
		<edge from-layer="637" from-port="2" to-layer="638" to-port="1" />
		<edge from-layer="638" from-port="2" to-layer="647" to-port="0" />
		<edge from-layer="639" from-port="0" to-layer="641" to-port="0" />
		<edge from-layer="639" from-port="0" to-layer="646" to-port="0" />
		<edge from-layer="640" from-port="0" to-layer="645" to-port="0" />
		<edge from-layer="640" from-port="0" to-layer="644" to-port="0" />
		<edge from-layer="641" from-port="1" to-layer="645" to-port="1" />
		<edge from-layer="642" from-port="0" to-layer="643" to-port="1" />
		<edge from-layer="643" from-port="2" to-layer="644" to-port="1" />
		<edge from-layer="644" from-port="2" to-layer="645" to-port="2" />
		<edge from-layer="645" from-port="3" to-layer="646" to-port="1" />
		<edge from-layer="646" from-port="2" to-layer="647" to-port="1" />
		<edge from-layer="647" from-port="2" to-layer="649" to-port="0" />
		<edge from-layer="648" from-port="1" to-layer="649" to-port="1" />
		<edge from-layer="649" from-port="2" to-layer="651" to-port="0" />
		<edge from-layer="650" from-port="0" to-layer="651" to-port="1" />
		<edge from-layer="651" from-port="2" to-layer="653" to-port="0" />
		<edge from-layer="652" from-port="0" to-layer="653" to-port="1" />
		<edge from-layer="653" from-port="2" to-layer="654" to-port="0" />
		<edge from-layer="654" from-port="1" to-layer="659" to-port="0" />
		<edge from-layer="655" from-port="0" to-layer="659" to-port="1" />
		<edge from-layer="656" from-port="0" to-layer="659" to-port="2" />
		<edge from-layer="657" from-port="0" to-layer="659" to-port="3" />
		<edge from-layer="658" from-port="0" to-layer="659" to-port="4" />
		<edge from-layer="659" from-port="5" to-layer="664" to-port="0" />
		<edge from-layer="660" from-port="0" to-layer="661" to-port="0" />
		<edge from-layer="661" from-port="1" to-layer="663" to-port="0" />
		<edge from-layer="662" from-port="0" to-layer="663" to-port="1" />
		<edge from-layer="663" from-port="2" to-layer="664" to-port="1" />
		<edge from-layer="664" from-port="2" to-layer="689" to-port="0" />
		<edge from-layer="664" from-port="2" to-layer="666" to-port="0" />
		<edge from-layer="665" from-port="0" to-layer="666" to-port="1" />
		<edge from-layer="666" from-port="2" to-layer="668" to-port="0" />
		<edge from-layer="667" from-port="0" to-layer="668" to-port="1" />
		<edge from-layer="668" from-port="2" to-layer="679" to-port="0" />
		<edge from-layer="668" from-port="2" to-layer="672" to-port="0" />
		<edge from-layer="669" from-port="0" to-layer="678" to-port="0" />
		<edge from-layer="669" from-port="0" to-layer="671" to-port="0" />
		<edge from-layer="670" from-port="0" to-layer="677" to-port="0" />
		<edge from-layer="670" from-port="0" to-layer="676" to-port="0" />
		<edge from-layer="671" from-port="1" to-layer="677" to-port="1" />
		<edge from-layer="672" from-port="1" to-layer="673" to-port="0" />
		<edge from-layer="673" from-port="1" to-layer="684" to-port="0" />
		<edge from-layer="673" from-port="1" to-layer="675" to-port="0" />
		<edge from-layer="674" from-port="0" to-layer="675" to-port="1" />
		<edge from-layer="675" from-port="2" to-layer="676" to-port="1" />
		<edge from-layer="676" from-port="2" to-layer="677" to-port="2" />
		<edge from-layer="677" from-port="3" to-layer="678" to-port="1" />
		<edge from-layer="678" from-port="2" to-layer="679" to-port="1" />
		<edge from-layer="679" from-port="2" to-layer="688" to-port="0" />
		<edge from-layer="680" from-port="0" to-layer="687" to-port="0" />
		<edge from-layer="680" from-port="0" to-layer="682" to-port="0" />
		<edge from-layer="681" from-port="0" to-layer="686" to-port="0" />
		<edge from-layer="681" from-port="0" to-layer="685" to-port="0" />
		<edge from-layer="682" from-port="1" to-layer="686" to-port="1" />
		<edge from-layer="683" from-port="0" to-layer="684" to-port="1" />
		<edge from-layer="684" from-port="2" to-layer="685" to-port="1" />
		<edge from-layer="685" from-port="2" to-layer="686" to-port="2" />
		<edge from-layer="686" from-port="3" to-layer="687" to-port="1" />
		<edge from-layer="687" from-port="2" to-layer="688" to-port="1" />
		<edge from-layer="688" from-port="2" to-layer="690" to-port="0" />
		<edge from-layer="689" from-port="1" to-layer="690" to-port="1" />
		<edge from-layer="690" from-port="2" to-layer="692" to-port="0" />
		<edge from-layer="691" from-port="0" to-layer="692" to-port="1" />
		<edge from-layer="692" from-port="2" to-layer="694" to-port="0" />
		<edge from-layer="693" from-port="0" to-layer="694" to-port="1" />
		<edge from-layer="694" from-port="2" to-layer="695" to-port="0" />
		<edge from-layer="695" from-port="1" to-layer="696" to-port="1" />
		<edge from-layer="696" from-port="2" to-layer="707" to-port="0" />
		<edge from-layer="696" from-port="2" to-layer="697" to-port="0" />
		<edge from-layer="697" from-port="1" to-layer="704" to-port="0" />
		<edge from-layer="698" from-port="0" to-layer="701" to-port="0" />
		<edge from-layer="698" from-port="0" to-layer="704" to-port="1" />
		<edge from-layer="699" from-port="0" to-layer="704" to-port="2" />
		<edge from-layer="700" from-port="0" to-layer="702" to-port="0" />
		<edge from-layer="701" from-port="1" to-layer="702" to-port="1" />
		<edge from-layer="702" from-port="2" to-layer="704" to-port="3" />
		<edge from-layer="703" from-port="0" to-layer="704" to-port="4" />
		<edge from-layer="704" from-port="5" to-layer="706" to-port="0" />
		<edge from-layer="705" from-port="0" to-layer="706" to-port="1" />
		<edge from-layer="706" from-port="2" to-layer="707" to-port="1" />
		<edge from-layer="707" from-port="2" to-layer="709" to-port="0" />
		<edge from-layer="708" from-port="0" to-layer="709" to-port="1" />
		<edge from-layer="709" from-port="2" to-layer="714" to-port="0" />
		<edge from-layer="709" from-port="2" to-layer="789" to-port="0" />
		<edge from-layer="709" from-port="2" to-layer="787" to-port="0" />
		<edge from-layer="710" from-port="0" to-layer="714" to-port="1" />
		<edge from-layer="711" from-port="0" to-layer="714" to-port="2" />
		<edge from-layer="712" from-port="0" to-layer="714" to-port="3" />
		<edge from-layer="713" from-port="0" to-layer="714" to-port="4" />
		<edge from-layer="714" from-port="5" to-layer="719" to-port="0" />
		<edge from-layer="715" from-port="0" to-layer="716" to-port="0" />
		<edge from-layer="716" from-port="1" to-layer="718" to-port="0" />
		<edge from-layer="717" from-port="0" to-layer="718" to-port="1" />
		<edge from-layer="718" from-port="2" to-layer="795" to-port="1" />
		<edge from-layer="718" from-port="2" to-layer="719" to-port="1" />
		<edge from-layer="719" from-port="2" to-layer="721" to-port="0" />
		<edge from-layer="719" from-port="2" to-layer="744" to-port="0" />
		<edge from-layer="720" from-port="0" to-layer="721" to-port="1" />
		<edge from-layer="721" from-port="2" to-layer="723" to-port="0" />
		<edge from-layer="722" from-port="0" to-layer="723" to-port="1" />
		<edge from-layer="723" from-port="2" to-layer="734" to-port="0" />
		<edge from-layer="723" from-port="2" to-layer="727" to-port="0" />
		<edge from-layer="724" from-port="0" to-layer="733" to-port="0" />
		<edge from-layer="724" from-port="0" to-layer="726" to-port="0" />
		<edge from-layer="725" from-port="0" to-layer="732" to-port="0" />
		<edge from-layer="725" from-port="0" to-layer="731" to-port="0" />
		<edge from-layer="726" from-port="1" to-layer="732" to-port="1" />
		<edge from-layer="727" from-port="1" to-layer="728" to-port="0" />
		<edge from-layer="728" from-port="1" to-layer="739" to-port="0" />
		<edge from-layer="728" from-port="1" to-layer="730" to-port="0" />
		<edge from-layer="729" from-port="0" to-layer="730" to-port="1" />
		<edge from-layer="730" from-port="2" to-layer="731" to-port="1" />
		<edge from-layer="731" from-port="2" to-layer="732" to-port="2" />
		<edge from-layer="732" from-port="3" to-layer="733" to-port="1" />
		<edge from-layer="733" from-port="2" to-layer="734" to-port="1" />
		<edge from-layer="734" from-port="2" to-layer="743" to-port="0" />
		<edge from-layer="735" from-port="0" to-layer="737" to-port="0" />
		<edge from-layer="735" from-port="0" to-layer="742" to-port="0" />
		<edge from-layer="736" from-port="0" to-layer="740" to-port="0" />
		<edge from-layer="736" from-port="0" to-layer="741" to-port="0" />
		<edge from-layer="737" from-port="1" to-layer="741" to-port="1" />
		<edge from-layer="738" from-port="0" to-layer="739" to-port="1" />
		<edge from-layer="739" from-port="2" to-layer="740" to-port="1" />
		<edge from-layer="740" from-port="2" to-layer="741" to-port="2" />
		<edge from-layer="741" from-port="3" to-layer="742" to-port="1" />
		<edge from-layer="742" from-port="2" to-layer="743" to-port="1" />
		<edge from-layer="743" from-port="2" to-layer="745" to-port="0" />
		<edge from-layer="744" from-port="1" to-layer="745" to-port="1" />
		<edge from-layer="745" from-port="2" to-layer="747" to-port="0" />
		<edge from-layer="746" from-port="0" to-layer="747" to-port="1" />
		<edge from-layer="746" from-port="0" to-layer="822" to-port="1" />
		<edge from-layer="747" from-port="2" to-layer="749" to-port="0" />
		<edge from-layer="748" from-port="0" to-layer="749" to-port="1" />
		<edge from-layer="748" from-port="0" to-layer="823" to-port="1" />
		<edge from-layer="749" from-port="2" to-layer="750" to-port="0" />
		<edge from-layer="750" from-port="1" to-layer="752" to-port="0" />
		<edge from-layer="750" from-port="1" to-layer="1273" to-port="0" />
		<edge from-layer="751" from-port="0" to-layer="752" to-port="1" />
		<edge from-layer="752" from-port="2" to-layer="763" to-port="0" />
		<edge from-layer="752" from-port="2" to-layer="753" to-port="0" />
		<edge from-layer="753" from-port="1" to-layer="760" to-port="0" />
		<edge from-layer="754" from-port="0" to-layer="757" to-port="0" />
		<edge from-layer="754" from-port="0" to-layer="760" to-port="1" />
		<edge from-layer="755" from-port="0" to-layer="760" to-port="2" />
		<edge from-layer="756" from-port="0" to-layer="758" to-port="0" />
		<edge from-layer="757" from-port="1" to-layer="758" to-port="1" />
		<edge from-layer="758" from-port="2" to-layer="760" to-port="3" />
		<edge from-layer="759" from-port="0" to-layer="760" to-port="4" />
		<edge from-layer="760" from-port="5" to-layer="762" to-port="0" />
		<edge from-layer="761" from-port="0" to-layer="762" to-port="1" />
		<edge from-layer="762" from-port="2" to-layer="763" to-port="1" />
		<edge from-layer="763" from-port="2" to-layer="765" to-port="0" />
		<edge from-layer="764" from-port="0" to-layer="765" to-port="1" />
		<edge from-layer="765" from-port="2" to-layer="766" to-port="0" />
		<edge from-layer="766" from-port="1" to-layer="767" to-port="0" />
		<edge from-layer="767" from-port="1" to-layer="768" to-port="0" />
		<edge from-layer="768" from-port="1" to-layer="770" to-port="0" />
		<edge from-layer="769" from-port="0" to-layer="770" to-port="1" />
		<edge from-layer="770" from-port="2" to-layer="772" to-port="0" />
		<edge from-layer="771" from-port="0" to-layer="772" to-port="1" />
		<edge from-layer="772" from-port="2" to-layer="774" to-port="0" />
		<edge from-layer="773" from-port="0" to-layer="774" to-port="1" />
		<edge from-layer="774" from-port="2" to-layer="779" to-port="0" />
		<edge from-layer="775" from-port="0" to-layer="779" to-port="1" />
		<edge from-layer="776" from-port="0" to-layer="779" to-port="2" />
		<edge from-layer="777" from-port="0" to-layer="779" to-port="3" />
		<edge from-layer="778" from-port="0" to-layer="779" to-port="4" />
		<edge from-layer="779" from-port="5" to-layer="784" to-port="0" />
		<edge from-layer="780" from-port="0" to-layer="781" to-port="0" />
		<edge from-layer="781" from-port="1" to-layer="783" to-port="0" />
		<edge from-layer="782" from-port="0" to-layer="783" to-port="1" />
		<edge from-layer="783" from-port="2" to-layer="784" to-port="1" />
		<edge from-layer="784" from-port="2" to-layer="786" to-port="0" />
		<edge from-layer="785" from-port="0" to-layer="786" to-port="1" />
		<edge from-layer="786" from-port="2" to-layer="788" to-port="0" />
		<edge from-layer="787" from-port="1" to-layer="788" to-port="1" />
		<edge from-layer="788" from-port="2" to-layer="789" to-port="1" />
		<edge from-layer="789" from-port="2" to-layer="794" to-port="0" />
		<edge from-layer="790" from-port="0" to-layer="794" to-port="1" />
		<edge from-layer="791" from-port="0" to-layer="794" to-port="2" />
		<edge from-layer="792" from-port="0" to-layer="794" to-port="3" />
		<edge from-layer="793" from-port="0" to-layer="794" to-port="4" />
		<edge from-layer="794" from-port="5" to-layer="795" to-port="0" />
		<edge from-layer="795" from-port="2" to-layer="797" to-port="0" />
		<edge from-layer="795" from-port="2" to-layer="820" to-port="0" />
		<edge from-layer="796" from-port="0" to-layer="797" to-port="1" />
		<edge from-layer="797" from-port="2" to-layer="799" to-port="0" />
		<edge from-layer="798" from-port="0" to-layer="799" to-port="1" />
		<edge from-layer="799" from-port="2" to-layer="810" to-port="0" />
		<edge from-layer="799" from-port="2" to-layer="803" to-port="0" />
		<edge from-layer="800" from-port="0" to-layer="809" to-port="0" />
		<edge from-layer="800" from-port="0" to-layer="802" to-port="0" />
		<edge from-layer="801" from-port="0" to-layer="808" to-port="0" />
		<edge from-layer="801" from-port="0" to-layer="807" to-port="0" />
		<edge from-layer="802" from-port="1" to-layer="808" to-port="1" />
		<edge from-layer="803" from-port="1" to-layer="804" to-port="0" />
		<edge from-layer="804" from-port="1" to-layer="815" to-port="0" />
		<edge from-layer="804" from-port="1" to-layer="806" to-port="0" />
		<edge from-layer="805" from-port="0" to-layer="806" to-port="1" />
		<edge from-layer="806" from-port="2" to-layer="807" to-port="1" />
		<edge from-layer="807" from-port="2" to-layer="808" to-port="2" />
		<edge from-layer="808" from-port="3" to-layer="809" to-port="1" />
		<edge from-layer="809" from-port="2" to-layer="810" to-port="1" />
		<edge from-layer="810" from-port="2" to-layer="819" to-port="0" />
		<edge from-layer="811" from-port="0" to-layer="818" to-port="0" />
		<edge from-layer="811" from-port="0" to-layer="813" to-port="0" />
		<edge from-layer="812" from-port="0" to-layer="817" to-port="0" />
		<edge from-layer="812" from-port="0" to-layer="816" to-port="0" />
		<edge from-layer="813" from-port="1" to-layer="817" to-port="1" />
		<edge from-layer="814" from-port="0" to-layer="815" to-port="1" />
		<edge from-layer="815" from-port="2" to-layer="816" to-port="1" />
		<edge from-layer="816" from-port="2" to-layer="817" to-port="2" />
		<edge from-layer="817" from-port="3" to-layer="818" to-port="1" />
		<edge from-layer="818" from-port="2" to-layer="819" to-port="1" />
		<edge from-layer="819" from-port="2" to-layer="821" to-port="0" />
		<edge from-layer="820" from-port="1" to-layer="821" to-port="1" />
		<edge from-layer="821" from-port="2" to-layer="822" to-port="0" />
		<edge from-layer="822" from-port="2" to-layer="823" to-port="0" />
		<edge from-layer="823" from-port="2" to-layer="824" to-port="0" />
		<edge from-layer="824" from-port="1" to-layer="829" to-port="0" />
		<edge from-layer="825" from-port="0" to-layer="829" to-port="1" />
		<edge from-layer="826" from-port="0" to-layer="829" to-port="2" />
		<edge from-layer="827" from-port="0" to-layer="829" to-port="3" />
		<edge from-layer="828" from-port="0" to-layer="829" to-port="4" />
		<edge from-layer="829" from-port="5" to-layer="834" to-port="0" />
		<edge from-layer="830" from-port="0" to-layer="831" to-port="0" />
		<edge from-layer="831" from-port="1" to-layer="833" to-port="0" />
		<edge from-layer="832" from-port="0" to-layer="833" to-port="1" />
		<edge from-layer="833" from-port="2" to-layer="834" to-port="1" />
		<edge from-layer="833" from-port="2" to-layer="1274" to-port="1" />
		<edge from-layer="834" from-port="2" to-layer="859" to-port="0" />
		<edge from-layer="834" from-port="2" to-layer="836" to-port="0" />
		<edge from-layer="835" from-port="0" to-layer="836" to-port="1" />
		<edge from-layer="836" from-port="2" to-layer="838" to-port="0" />
		<edge from-layer="837" from-port="0" to-layer="838" to-port="1" />
		<edge from-layer="838" from-port="2" to-layer="842" to-port="0" />
		<edge from-layer="838" from-port="2" to-layer="849" to-port="0" />
		<edge from-layer="839" from-port="0" to-layer="841" to-port="0" />
		<edge from-layer="839" from-port="0" to-layer="848" to-port="0" />
		<edge from-layer="840" from-port="0" to-layer="846" to-port="0" />
		<edge from-layer="840" from-port="0" to-layer="847" to-port="0" />
		<edge from-layer="841" from-port="1" to-layer="847" to-port="1" />
		<edge from-layer="842" from-port="1" to-layer="843" to-port="0" />
		<edge from-layer="843" from-port="1" to-layer="845" to-port="0" />
		<edge from-layer="843" from-port="1" to-layer="854" to-port="0" />
		<edge from-layer="844" from-port="0" to-layer="845" to-port="1" />
		<edge from-layer="845" from-port="2" to-layer="846" to-port="1" />
		<edge from-layer="846" from-port="2" to-layer="847" to-port="2" />
		<edge from-layer="847" from-port="3" to-layer="848" to-port="1" />
		<edge from-layer="848" from-port="2" to-layer="849" to-port="1" />
		<edge from-layer="849" from-port="2" to-layer="858" to-port="0" />
		<edge from-layer="850" from-port="0" to-layer="857" to-port="0" />
		<edge from-layer="850" from-port="0" to-layer="852" to-port="0" />
		<edge from-layer="851" from-port="0" to-layer="855" to-port="0" />
		<edge from-layer="851" from-port="0" to-layer="856" to-port="0" />
		<edge from-layer="852" from-port="1" to-layer="856" to-port="1" />
		<edge from-layer="853" from-port="0" to-layer="854" to-port="1" />
		<edge from-layer="854" from-port="2" to-layer="855" to-port="1" />
		<edge from-layer="855" from-port="2" to-layer="856" to-port="2" />
		<edge from-layer="856" from-port="3" to-layer="857" to-port="1" />
		<edge from-layer="857" from-port="2" to-layer="858" to-port="1" />
		<edge from-layer="858" from-port="2" to-layer="860" to-port="0" />
		<edge from-layer="859" from-port="1" to-layer="860" to-port="1" />
		<edge from-layer="860" from-port="2" to-layer="862" to-port="0" />
		<edge from-layer="861" from-port="0" to-layer="862" to-port="1" />
		<edge from-layer="861" from-port="0" to-layer="1301" to-port="1" />
		<edge from-layer="862" from-port="2" to-layer="864" to-port="0" />
		<edge from-layer="863" from-port="0" to-layer="1302" to-port="1" />
		<edge from-layer="863" from-port="0" to-layer="864" to-port="1" />
		<edge from-layer="864" from-port="2" to-layer="865" to-port="0" />
		<edge from-layer="865" from-port="1" to-layer="1385" to-port="0" />
		<edge from-layer="866" from-port="0" to-layer="885" to-port="0" />
		<edge from-layer="867" from-port="0" to-layer="869" to-port="0" />
		<edge from-layer="868" from-port="0" to-layer="869" to-port="1" />
		<edge from-layer="869" from-port="2" to-layer="871" to-port="0" />
		<edge from-layer="870" from-port="0" to-layer="871" to-port="1" />
		<edge from-layer="871" from-port="2" to-layer="875" to-port="0" />
		<edge from-layer="872" from-port="0" to-layer="874" to-port="0" />
		<edge from-layer="873" from-port="0" to-layer="874" to-port="1" />
		<edge from-layer="874" from-port="2" to-layer="875" to-port="1" />
		<edge from-layer="875" from-port="2" to-layer="876" to-port="0" />
		<edge from-layer="876" from-port="1" to-layer="878" to-port="0" />
		<edge from-layer="877" from-port="0" to-layer="878" to-port="1" />
		<edge from-layer="878" from-port="2" to-layer="880" to-port="0" />
		<edge from-layer="879" from-port="0" to-layer="880" to-port="1" />
		<edge from-layer="880" from-port="2" to-layer="884" to-port="0" />
		<edge from-layer="881" from-port="0" to-layer="883" to-port="0" />
		<edge from-layer="882" from-port="0" to-layer="883" to-port="1" />
		<edge from-layer="883" from-port="2" to-layer="884" to-port="1" />
		<edge from-layer="884" from-port="2" to-layer="885" to-port="1" />
		<edge from-layer="885" from-port="2" to-layer="887" to-port="0" />
		<edge from-layer="886" from-port="0" to-layer="887" to-port="1" />
		<edge from-layer="887" from-port="2" to-layer="896" to-port="0" />
		<edge from-layer="888" from-port="0" to-layer="895" to-port="2" />
		<edge from-layer="888" from-port="0" to-layer="894" to-port="0" />
		<edge from-layer="889" from-port="0" to-layer="891" to-port="0" />
		<edge from-layer="890" from-port="0" to-layer="891" to-port="1" />
		<edge from-layer="891" from-port="2" to-layer="895" to-port="1" />
		<edge from-layer="891" from-port="2" to-layer="893" to-port="0" />
		<edge from-layer="892" from-port="0" to-layer="893" to-port="1" />
		<edge from-layer="893" from-port="2" to-layer="894" to-port="1" />
		<edge from-layer="894" from-port="2" to-layer="895" to-port="0" />
		<edge from-layer="895" from-port="3" to-layer="896" to-port="1" />
		<edge from-layer="896" from-port="2" to-layer="1072" to-port="0" />
		<edge from-layer="896" from-port="2" to-layer="1124" to-port="0" />
		<edge from-layer="896" from-port="2" to-layer="1030" to-port="0" />
		<edge from-layer="897" from-port="0" to-layer="1117" to-port="0" />
		<edge from-layer="898" from-port="1" to-layer="913" to-port="0" />
		<edge from-layer="898" from-port="1" to-layer="905" to-port="0" />
		<edge from-layer="899" from-port="0" to-layer="902" to-port="0" />
		<edge from-layer="899" from-port="0" to-layer="905" to-port="1" />
		<edge from-layer="900" from-port="0" to-layer="905" to-port="2" />
		<edge from-layer="901" from-port="0" to-layer="903" to-port="0" />
		<edge from-layer="902" from-port="1" to-layer="903" to-port="1" />
		<edge from-layer="903" from-port="2" to-layer="905" to-port="3" />
		<edge from-layer="904" from-port="0" to-layer="905" to-port="4" />
		<edge from-layer="905" from-port="5" to-layer="914" to-port="0" />
		<edge from-layer="906" from-port="0" to-layer="914" to-port="1" />
		<edge from-layer="907" from-port="0" to-layer="910" to-port="0" />
		<edge from-layer="907" from-port="0" to-layer="913" to-port="1" />
		<edge from-layer="908" from-port="0" to-layer="913" to-port="2" />
		<edge from-layer="909" from-port="0" to-layer="911" to-port="0" />
		<edge from-layer="910" from-port="1" to-layer="911" to-port="1" />
		<edge from-layer="911" from-port="2" to-layer="913" to-port="3" />
		<edge from-layer="912" from-port="0" to-layer="913" to-port="4" />
		<edge from-layer="913" from-port="5" to-layer="914" to-port="2" />
		<edge from-layer="914" from-port="3" to-layer="915" to-port="1" />
		<edge from-layer="915" from-port="2" to-layer="920" to-port="0" />
		<edge from-layer="916" from-port="0" to-layer="920" to-port="1" />
		<edge from-layer="917" from-port="0" to-layer="920" to-port="2" />
		<edge from-layer="918" from-port="0" to-layer="920" to-port="3" />
		<edge from-layer="919" from-port="0" to-layer="920" to-port="4" />
		<edge from-layer="920" from-port="5" to-layer="925" to-port="0" />
		<edge from-layer="921" from-port="0" to-layer="922" to-port="0" />
		<edge from-layer="922" from-port="1" to-layer="924" to-port="0" />
		<edge from-layer="923" from-port="0" to-layer="924" to-port="1" />
		<edge from-layer="924" from-port="2" to-layer="925" to-port="1" />
		<edge from-layer="925" from-port="2" to-layer="936" to-port="0" />
		<edge from-layer="925" from-port="2" to-layer="929" to-port="0" />
		<edge from-layer="926" from-port="0" to-layer="935" to-port="0" />
		<edge from-layer="926" from-port="0" to-layer="928" to-port="0" />
		<edge from-layer="927" from-port="0" to-layer="933" to-port="0" />
		<edge from-layer="927" from-port="0" to-layer="934" to-port="0" />
		<edge from-layer="928" from-port="1" to-layer="934" to-port="1" />
		<edge from-layer="929" from-port="1" to-layer="930" to-port="0" />
		<edge from-layer="930" from-port="1" to-layer="932" to-port="0" />
		<edge from-layer="931" from-port="0" to-layer="932" to-port="1" />
		<edge from-layer="932" from-port="2" to-layer="933" to-port="1" />
		<edge from-layer="933" from-port="2" to-layer="934" to-port="2" />
		<edge from-layer="934" from-port="3" to-layer="935" to-port="1" />
		<edge from-layer="935" from-port="2" to-layer="936" to-port="1" />
		<edge from-layer="936" from-port="2" to-layer="938" to-port="0" />
		<edge from-layer="937" from-port="0" to-layer="938" to-port="1" />
		<edge from-layer="938" from-port="2" to-layer="959" to-port="0" />
		<edge from-layer="939" from-port="0" to-layer="943" to-port="0" />
		<edge from-layer="940" from-port="0" to-layer="942" to-port="0" />
		<edge from-layer="941" from-port="0" to-layer="942" to-port="1" />
		<edge from-layer="942" from-port="2" to-layer="943" to-port="1" />
		<edge from-layer="943" from-port="2" to-layer="945" to-port="0" />
		<edge from-layer="944" from-port="0" to-layer="945" to-port="1" />
		<edge from-layer="945" from-port="2" to-layer="950" to-port="0" />
		<edge from-layer="946" from-port="0" to-layer="950" to-port="1" />
		<edge from-layer="947" from-port="0" to-layer="950" to-port="2" />
		<edge from-layer="948" from-port="0" to-layer="950" to-port="3" />
		<edge from-layer="949" from-port="0" to-layer="950" to-port="4" />
		<edge from-layer="950" from-port="5" to-layer="952" to-port="0" />
		<edge from-layer="951" from-port="0" to-layer="952" to-port="1" />
		<edge from-layer="952" from-port="2" to-layer="954" to-port="0" />
		<edge from-layer="953" from-port="0" to-layer="954" to-port="1" />
		<edge from-layer="954" from-port="2" to-layer="955" to-port="0" />
		<edge from-layer="955" from-port="1" to-layer="957" to-port="0" />
		<edge from-layer="956" from-port="0" to-layer="957" to-port="1" />
		<edge from-layer="957" from-port="3" to-layer="959" to-port="2" />
		<edge from-layer="957" from-port="2" to-layer="959" to-port="1" />
		<edge from-layer="958" from-port="0" to-layer="959" to-port="3" />
		<edge from-layer="959" from-port="4" to-layer="961" to-port="0" />
		<edge from-layer="960" from-port="0" to-layer="961" to-port="1" />
		<edge from-layer="961" from-port="2" to-layer="963" to-port="0" />
		<edge from-layer="962" from-port="0" to-layer="963" to-port="1" />
		<edge from-layer="963" from-port="2" to-layer="1069" to-port="0" />
		<edge from-layer="964" from-port="0" to-layer="965" to-port="1" />
		<edge from-layer="965" from-port="2" to-layer="967" to-port="0" />
		<edge from-layer="965" from-port="2" to-layer="974" to-port="0" />
		<edge from-layer="966" from-port="0" to-layer="967" to-port="2" />
		<edge from-layer="967" from-port="3" to-layer="969" to-port="0" />
		<edge from-layer="967" from-port="3" to-layer="977" to-port="1" />
		<edge from-layer="968" from-port="0" to-layer="969" to-port="1" />
		<edge from-layer="969" from-port="2" to-layer="999" to-port="0" />
		<edge from-layer="970" from-port="0" to-layer="974" to-port="1" />
		<edge from-layer="971" from-port="0" to-layer="974" to-port="2" />
		<edge from-layer="972" from-port="0" to-layer="974" to-port="3" />
		<edge from-layer="973" from-port="0" to-layer="974" to-port="4" />
		<edge from-layer="974" from-port="5" to-layer="981" to-port="0" />
		<edge from-layer="975" from-port="0" to-layer="978" to-port="0" />
		<edge from-layer="976" from-port="0" to-layer="977" to-port="0" />
		<edge from-layer="977" from-port="2" to-layer="978" to-port="1" />
		<edge from-layer="978" from-port="2" to-layer="980" to-port="0" />
		<edge from-layer="979" from-port="0" to-layer="980" to-port="1" />
		<edge from-layer="980" from-port="2" to-layer="981" to-port="1" />
		<edge from-layer="981" from-port="2" to-layer="983" to-port="0" />
		<edge from-layer="982" from-port="0" to-layer="983" to-port="1" />
		<edge from-layer="983" from-port="2" to-layer="992" to-port="0" />
		<edge from-layer="983" from-port="2" to-layer="985" to-port="0" />
		<edge from-layer="983" from-port="2" to-layer="1025" to-port="0" />
		<edge from-layer="984" from-port="0" to-layer="985" to-port="2" />
		<edge from-layer="985" from-port="3" to-layer="987" to-port="0" />
		<edge from-layer="985" from-port="3" to-layer="989" to-port="0" />
		<edge from-layer="986" from-port="0" to-layer="987" to-port="1" />
		<edge from-layer="987" from-port="2" to-layer="990" to-port="0" />
		<edge from-layer="988" from-port="0" to-layer="989" to-port="1" />
		<edge from-layer="989" from-port="2" to-layer="990" to-port="1" />
		<edge from-layer="990" from-port="2" to-layer="995" to-port="0" />
		<edge from-layer="991" from-port="0" to-layer="992" to-port="2" />
		<edge from-layer="992" from-port="3" to-layer="997" to-port="0" />
		<edge from-layer="992" from-port="3" to-layer="994" to-port="0" />
		<edge from-layer="993" from-port="0" to-layer="994" to-port="1" />
		<edge from-layer="994" from-port="2" to-layer="995" to-port="1" />
		<edge from-layer="995" from-port="2" to-layer="998" to-port="0" />
		<edge from-layer="996" from-port="0" to-layer="997" to-port="1" />
		<edge from-layer="997" from-port="2" to-layer="998" to-port="1" />
		<edge from-layer="998" from-port="2" to-layer="999" to-port="1" />
		<edge from-layer="999" from-port="2" to-layer="1000" to-port="0" />
		<edge from-layer="1000" from-port="2" to-layer="1001" to-port="0" />
		<edge from-layer="1000" from-port="2" to-layer="1077" to-port="0" />
		<edge from-layer="1001" from-port="1" to-layer="1003" to-port="0" />
		<edge from-layer="1002" from-port="0" to-layer="1003" to-port="1" />
		<edge from-layer="1003" from-port="2" to-layer="1005" to-port="0" />
		<edge from-layer="1004" from-port="0" to-layer="1005" to-port="1" />
		<edge from-layer="1005" from-port="2" to-layer="1007" to-port="0" />
		<edge from-layer="1006" from-port="0" to-layer="1007" to-port="1" />
		<edge from-layer="1007" from-port="3" to-layer="1009" to-port="0" />
		<edge from-layer="1007" from-port="3" to-layer="1077" to-port="1" />
		<edge from-layer="1007" from-port="3" to-layer="1014" to-port="0" />
		<edge from-layer="1008" from-port="0" to-layer="1009" to-port="1" />
		<edge from-layer="1009" from-port="2" to-layer="1011" to-port="0" />
		<edge from-layer="1010" from-port="0" to-layer="1011" to-port="1" />
		<edge from-layer="1011" from-port="2" to-layer="1012" to-port="0" />
		<edge from-layer="1012" from-port="1" to-layer="1043" to-port="0" />
		<edge from-layer="1013" from-port="0" to-layer="1014" to-port="1" />
		<edge from-layer="1014" from-port="2" to-layer="1024" to-port="0" />
		<edge from-layer="1015" from-port="0" to-layer="1021" to-port="0" />
		<edge from-layer="1016" from-port="0" to-layer="1018" to-port="0" />
		<edge from-layer="1017" from-port="0" to-layer="1018" to-port="1" />
		<edge from-layer="1018" from-port="2" to-layer="1020" to-port="0" />
		<edge from-layer="1018" from-port="2" to-layer="1023" to-port="1" />
		<edge from-layer="1019" from-port="0" to-layer="1020" to-port="1" />
		<edge from-layer="1020" from-port="2" to-layer="1021" to-port="1" />
		<edge from-layer="1021" from-port="2" to-layer="1023" to-port="0" />
		<edge from-layer="1022" from-port="0" to-layer="1023" to-port="2" />
		<edge from-layer="1023" from-port="3" to-layer="1024" to-port="1" />
		<edge from-layer="1024" from-port="2" to-layer="1025" to-port="1" />
		<edge from-layer="1025" from-port="2" to-layer="1027" to-port="0" />
		<edge from-layer="1026" from-port="0" to-layer="1027" to-port="1" />
		<edge from-layer="1027" from-port="2" to-layer="1036" to-port="0" />
		<edge from-layer="1028" from-port="0" to-layer="1031" to-port="0" />
		<edge from-layer="1029" from-port="0" to-layer="1030" to-port="1" />
		<edge from-layer="1030" from-port="2" to-layer="1031" to-port="1" />
		<edge from-layer="1031" from-port="2" to-layer="1033" to-port="0" />
		<edge from-layer="1032" from-port="0" to-layer="1033" to-port="1" />
		<edge from-layer="1033" from-port="2" to-layer="1035" to-port="0" />
		<edge from-layer="1034" from-port="0" to-layer="1035" to-port="1" />
		<edge from-layer="1035" from-port="2" to-layer="1036" to-port="1" />
		<edge from-layer="1036" from-port="2" to-layer="1057" to-port="0" />
		<edge from-layer="1036" from-port="2" to-layer="1038" to-port="0" />
		<edge from-layer="1037" from-port="0" to-layer="1038" to-port="2" />
		<edge from-layer="1038" from-port="3" to-layer="1040" to-port="0" />
		<edge from-layer="1039" from-port="0" to-layer="1040" to-port="1" />
		<edge from-layer="1040" from-port="2" to-layer="1042" to-port="0" />
		<edge from-layer="1041" from-port="0" to-layer="1042" to-port="1" />
		<edge from-layer="1042" from-port="2" to-layer="1089" to-port="0" />
		<edge from-layer="1042" from-port="2" to-layer="1091" to-port="0" />
		<edge from-layer="1042" from-port="2" to-layer="1043" to-port="1" />
		<edge from-layer="1043" from-port="2" to-layer="1045" to-port="0" />
		<edge from-layer="1044" from-port="0" to-layer="1045" to-port="1" />
		<edge from-layer="1045" from-port="2" to-layer="1051" to-port="0" />
		<edge from-layer="1046" from-port="0" to-layer="1048" to-port="0" />
		<edge from-layer="1047" from-port="0" to-layer="1048" to-port="1" />
		<edge from-layer="1048" from-port="2" to-layer="1050" to-port="0" />
		<edge from-layer="1049" from-port="0" to-layer="1050" to-port="1" />
		<edge from-layer="1050" from-port="2" to-layer="1051" to-port="1" />
		<edge from-layer="1051" from-port="2" to-layer="1053" to-port="0" />
		<edge from-layer="1052" from-port="0" to-layer="1053" to-port="1" />
		<edge from-layer="1053" from-port="2" to-layer="1055" to-port="0" />
		<edge from-layer="1054" from-port="0" to-layer="1055" to-port="1" />
		<edge from-layer="1055" from-port="2" to-layer="1064" to-port="0" />
		<edge from-layer="1056" from-port="0" to-layer="1057" to-port="2" />
		<edge from-layer="1057" from-port="3" to-layer="1059" to-port="0" />
		<edge from-layer="1058" from-port="0" to-layer="1059" to-port="1" />
		<edge from-layer="1059" from-port="2" to-layer="1061" to-port="0" />
		<edge from-layer="1060" from-port="0" to-layer="1061" to-port="1" />
		<edge from-layer="1061" from-port="2" to-layer="1063" to-port="0" />
		<edge from-layer="1062" from-port="0" to-layer="1063" to-port="1" />
		<edge from-layer="1063" from-port="2" to-layer="1064" to-port="1" />
		<edge from-layer="1064" from-port="2" to-layer="1066" to-port="0" />
		<edge from-layer="1065" from-port="0" to-layer="1066" to-port="1" />
		<edge from-layer="1066" from-port="2" to-layer="1068" to-port="0" />
		<edge from-layer="1067" from-port="0" to-layer="1068" to-port="1" />
		<edge from-layer="1068" from-port="2" to-layer="1069" to-port="1" />
		<edge from-layer="1069" from-port="2" to-layer="1099" to-port="0" />
		<edge from-layer="1070" from-port="0" to-layer="1073" to-port="0" />
		<edge from-layer="1071" from-port="0" to-layer="1072" to-port="1" />
		<edge from-layer="1072" from-port="2" to-layer="1073" to-port="1" />
		<edge from-layer="1073" from-port="2" to-layer="1075" to-port="0" />
		<edge from-layer="1074" from-port="0" to-layer="1075" to-port="1" />
		<edge from-layer="1075" from-port="2" to-layer="1076" to-port="0" />
		<edge from-layer="1076" from-port="1" to-layer="1087" to-port="0" />
		<edge from-layer="1077" from-port="2" to-layer="1078" to-port="0" />
		<edge from-layer="1078" from-port="1" to-layer="1081" to-port="0" />
		<edge from-layer="1078" from-port="1" to-layer="1084" to-port="0" />
		<edge from-layer="1079" from-port="0" to-layer="1083" to-port="0" />
		<edge from-layer="1080" from-port="0" to-layer="1082" to-port="0" />
		<edge from-layer="1081" from-port="2" to-layer="1082" to-port="1" />
		<edge from-layer="1081" from-port="2" to-layer="1119" to-port="0" />
		<edge from-layer="1082" from-port="2" to-layer="1083" to-port="1" />
		<edge from-layer="1083" from-port="2" to-layer="1084" to-port="1" />
		<edge from-layer="1084" from-port="2" to-layer="1086" to-port="0" />
		<edge from-layer="1085" from-port="0" to-layer="1086" to-port="1" />
		<edge from-layer="1086" from-port="2" to-layer="1087" to-port="1" />
		<edge from-layer="1087" from-port="2" to-layer="1094" to-port="0" />
		<edge from-layer="1088" from-port="0" to-layer="1089" to-port="1" />
		<edge from-layer="1089" from-port="2" to-layer="1092" to-port="0" />
		<edge from-layer="1090" from-port="0" to-layer="1091" to-port="1" />
		<edge from-layer="1091" from-port="2" to-layer="1092" to-port="1" />
		<edge from-layer="1092" from-port="2" to-layer="1093" to-port="0" />
		<edge from-layer="1093" from-port="1" to-layer="1094" to-port="1" />
		<edge from-layer="1094" from-port="2" to-layer="1096" to-port="0" />
		<edge from-layer="1095" from-port="0" to-layer="1096" to-port="1" />
		<edge from-layer="1096" from-port="2" to-layer="1098" to-port="0" />
		<edge from-layer="1097" from-port="0" to-layer="1098" to-port="1" />
		<edge from-layer="1098" from-port="2" to-layer="1099" to-port="1" />
		<edge from-layer="1099" from-port="2" to-layer="1100" to-port="0" />
		<edge from-layer="1100" from-port="2" to-layer="1102" to-port="0" />
		<edge from-layer="1101" from-port="0" to-layer="1102" to-port="1" />
		<edge from-layer="1102" from-port="2" to-layer="1104" to-port="0" />
		<edge from-layer="1103" from-port="0" to-layer="1104" to-port="1" />
		<edge from-layer="1104" from-port="2" to-layer="1106" to-port="0" />
		<edge from-layer="1105" from-port="0" to-layer="1106" to-port="1" />
		<edge from-layer="1106" from-port="2" to-layer="1111" to-port="0" />
		<edge from-layer="1107" from-port="0" to-layer="1111" to-port="1" />
		<edge from-layer="1108" from-port="0" to-layer="1111" to-port="2" />
		<edge from-layer="1109" from-port="0" to-layer="1111" to-port="3" />
		<edge from-layer="1110" from-port="0" to-layer="1111" to-port="4" />
		<edge from-layer="1111" from-port="5" to-layer="1116" to-port="0" />
		<edge from-layer="1112" from-port="0" to-layer="1113" to-port="0" />
		<edge from-layer="1113" from-port="1" to-layer="1115" to-port="0" />
		<edge from-layer="1114" from-port="0" to-layer="1115" to-port="1" />
		<edge from-layer="1115" from-port="2" to-layer="1116" to-port="1" />
		<edge from-layer="1116" from-port="2" to-layer="1117" to-port="1" />
		<edge from-layer="1117" from-port="2" to-layer="1123" to-port="0" />
		<edge from-layer="1118" from-port="0" to-layer="1119" to-port="1" />
		<edge from-layer="1119" from-port="2" to-layer="1121" to-port="0" />
		<edge from-layer="1120" from-port="0" to-layer="1121" to-port="1" />
		<edge from-layer="1121" from-port="2" to-layer="1122" to-port="0" />
		<edge from-layer="1122" from-port="1" to-layer="1123" to-port="1" />
		<edge from-layer="1123" from-port="2" to-layer="1124" to-port="1" />
		<edge from-layer="1124" from-port="2" to-layer="1129" to-port="0" />
		<edge from-layer="1125" from-port="0" to-layer="1128" to-port="0" />
		<edge from-layer="1126" from-port="0" to-layer="1128" to-port="1" />
		<edge from-layer="1127" from-port="0" to-layer="1128" to-port="2" />
		<edge from-layer="1128" from-port="3" to-layer="1129" to-port="1" />
		<edge from-layer="1129" from-port="2" to-layer="1131" to-port="0" />
		<edge from-layer="1130" from-port="0" to-layer="1131" to-port="1" />
		<edge from-layer="1131" from-port="2" to-layer="1133" to-port="0" />
		<edge from-layer="1132" from-port="0" to-layer="1133" to-port="1" />
		<edge from-layer="1133" from-port="2" to-layer="1140" to-port="0" />
		<edge from-layer="1133" from-port="2" to-layer="1159" to-port="0" />
		<edge from-layer="1134" from-port="0" to-layer="1158" to-port="0" />
		<edge from-layer="1135" from-port="0" to-layer="1146" to-port="0" />
		<edge from-layer="1136" from-port="0" to-layer="1140" to-port="1" />
		<edge from-layer="1137" from-port="0" to-layer="1140" to-port="2" />
		<edge from-layer="1138" from-port="0" to-layer="1140" to-port="3" />
		<edge from-layer="1139" from-port="0" to-layer="1140" to-port="4" />
		<edge from-layer="1140" from-port="5" to-layer="1145" to-port="0" />
		<edge from-layer="1141" from-port="0" to-layer="1142" to-port="0" />
		<edge from-layer="1142" from-port="1" to-layer="1144" to-port="0" />
		<edge from-layer="1143" from-port="0" to-layer="1144" to-port="1" />
		<edge from-layer="1144" from-port="2" to-layer="1145" to-port="1" />
		<edge from-layer="1145" from-port="2" to-layer="1146" to-port="1" />
		<edge from-layer="1146" from-port="2" to-layer="1147" to-port="0" />
		<edge from-layer="1147" from-port="1" to-layer="1152" to-port="0" />
		<edge from-layer="1148" from-port="0" to-layer="1152" to-port="1" />
		<edge from-layer="1149" from-port="0" to-layer="1152" to-port="2" />
		<edge from-layer="1150" from-port="0" to-layer="1152" to-port="3" />
		<edge from-layer="1151" from-port="0" to-layer="1152" to-port="4" />
		<edge from-layer="1152" from-port="5" to-layer="1157" to-port="0" />
		<edge from-layer="1153" from-port="0" to-layer="1154" to-port="0" />
		<edge from-layer="1154" from-port="1" to-layer="1156" to-port="0" />
		<edge from-layer="1155" from-port="0" to-layer="1156" to-port="1" />
		<edge from-layer="1156" from-port="2" to-layer="1157" to-port="1" />
		<edge from-layer="1157" from-port="2" to-layer="1158" to-port="1" />
		<edge from-layer="1158" from-port="2" to-layer="1159" to-port="1" />
		<edge from-layer="1159" from-port="2" to-layer="1164" to-port="0" />
		<edge from-layer="1160" from-port="0" to-layer="1163" to-port="0" />
		<edge from-layer="1161" from-port="0" to-layer="1163" to-port="1" />
		<edge from-layer="1162" from-port="0" to-layer="1163" to-port="2" />
		<edge from-layer="1163" from-port="3" to-layer="1164" to-port="1" />
		<edge from-layer="1164" from-port="2" to-layer="1166" to-port="0" />
		<edge from-layer="1165" from-port="0" to-layer="1166" to-port="1" />
		<edge from-layer="1166" from-port="2" to-layer="1168" to-port="0" />
		<edge from-layer="1167" from-port="0" to-layer="1168" to-port="1" />
		<edge from-layer="1168" from-port="2" to-layer="1170" to-port="0" />
		<edge from-layer="1169" from-port="0" to-layer="1170" to-port="1" />
		<edge from-layer="1170" from-port="2" to-layer="1172" to-port="0" />
		<edge from-layer="1171" from-port="0" to-layer="1172" to-port="1" />
		<edge from-layer="1172" from-port="2" to-layer="1255" to-port="0" />
		<edge from-layer="1172" from-port="2" to-layer="1177" to-port="0" />
		<edge from-layer="1173" from-port="0" to-layer="1177" to-port="1" />
		<edge from-layer="1174" from-port="0" to-layer="1177" to-port="2" />
		<edge from-layer="1175" from-port="0" to-layer="1177" to-port="3" />
		<edge from-layer="1176" from-port="0" to-layer="1177" to-port="4" />
		<edge from-layer="1177" from-port="5" to-layer="1182" to-port="0" />
		<edge from-layer="1178" from-port="0" to-layer="1179" to-port="0" />
		<edge from-layer="1179" from-port="1" to-layer="1181" to-port="0" />
		<edge from-layer="1180" from-port="0" to-layer="1181" to-port="1" />
		<edge from-layer="1181" from-port="2" to-layer="1182" to-port="1" />
		<edge from-layer="1182" from-port="2" to-layer="1207" to-port="0" />
		<edge from-layer="1182" from-port="2" to-layer="1184" to-port="0" />
		<edge from-layer="1183" from-port="0" to-layer="1184" to-port="1" />
		<edge from-layer="1184" from-port="2" to-layer="1186" to-port="0" />
		<edge from-layer="1185" from-port="0" to-layer="1186" to-port="1" />
		<edge from-layer="1186" from-port="2" to-layer="1197" to-port="0" />
		<edge from-layer="1186" from-port="2" to-layer="1190" to-port="0" />
		<edge from-layer="1187" from-port="0" to-layer="1196" to-port="0" />
		<edge from-layer="1187" from-port="0" to-layer="1189" to-port="0" />
		<edge from-layer="1188" from-port="0" to-layer="1194" to-port="0" />
		<edge from-layer="1188" from-port="0" to-layer="1195" to-port="0" />
		<edge from-layer="1189" from-port="1" to-layer="1195" to-port="1" />
		<edge from-layer="1190" from-port="1" to-layer="1191" to-port="0" />
		<edge from-layer="1191" from-port="1" to-layer="1193" to-port="0" />
		<edge from-layer="1191" from-port="1" to-layer="1202" to-port="0" />
		<edge from-layer="1192" from-port="0" to-layer="1193" to-port="1" />
		<edge from-layer="1193" from-port="2" to-layer="1194" to-port="1" />
		<edge from-layer="1194" from-port="2" to-layer="1195" to-port="2" />
		<edge from-layer="1195" from-port="3" to-layer="1196" to-port="1" />
		<edge from-layer="1196" from-port="2" to-layer="1197" to-port="1" />
		<edge from-layer="1197" from-port="2" to-layer="1206" to-port="0" />
		<edge from-layer="1198" from-port="0" to-layer="1200" to-port="0" />
		<edge from-layer="1198" from-port="0" to-layer="1205" to-port="0" />
		<edge from-layer="1199" from-port="0" to-layer="1203" to-port="0" />
		<edge from-layer="1199" from-port="0" to-layer="1204" to-port="0" />
		<edge from-layer="1200" from-port="1" to-layer="1204" to-port="1" />
		<edge from-layer="1201" from-port="0" to-layer="1202" to-port="1" />
		<edge from-layer="1202" from-port="2" to-layer="1203" to-port="1" />
		<edge from-layer="1203" from-port="2" to-layer="1204" to-port="2" />
		<edge from-layer="1204" from-port="3" to-layer="1205" to-port="1" />
		<edge from-layer="1205" from-port="2" to-layer="1206" to-port="1" />
		<edge from-layer="1206" from-port="2" to-layer="1208" to-port="0" />
		<edge from-layer="1207" from-port="1" to-layer="1208" to-port="1" />
		<edge from-layer="1208" from-port="2" to-layer="1210" to-port="0" />
		<edge from-layer="1209" from-port="0" to-layer="1210" to-port="1" />
		<edge from-layer="1210" from-port="2" to-layer="1212" to-port="0" />
		<edge from-layer="1211" from-port="0" to-layer="1212" to-port="1" />
		<edge from-layer="1212" from-port="2" to-layer="1213" to-port="0" />
		<edge from-layer="1213" from-port="1" to-layer="1218" to-port="0" />
		<edge from-layer="1214" from-port="0" to-layer="1218" to-port="1" />
		<edge from-layer="1215" from-port="0" to-layer="1218" to-port="2" />
		<edge from-layer="1216" from-port="0" to-layer="1218" to-port="3" />
		<edge from-layer="1217" from-port="0" to-layer="1218" to-port="4" />
		<edge from-layer="1218" from-port="5" to-layer="1223" to-port="0" />
		<edge from-layer="1219" from-port="0" to-layer="1220" to-port="0" />
		<edge from-layer="1220" from-port="1" to-layer="1222" to-port="0" />
		<edge from-layer="1221" from-port="0" to-layer="1222" to-port="1" />
		<edge from-layer="1222" from-port="2" to-layer="1223" to-port="1" />
		<edge from-layer="1223" from-port="2" to-layer="1248" to-port="0" />
		<edge from-layer="1223" from-port="2" to-layer="1225" to-port="0" />
		<edge from-layer="1224" from-port="0" to-layer="1225" to-port="1" />
		<edge from-layer="1225" from-port="2" to-layer="1227" to-port="0" />
		<edge from-layer="1226" from-port="0" to-layer="1227" to-port="1" />
		<edge from-layer="1227" from-port="2" to-layer="1238" to-port="0" />
		<edge from-layer="1227" from-port="2" to-layer="1231" to-port="0" />
		<edge from-layer="1228" from-port="0" to-layer="1237" to-port="0" />
		<edge from-layer="1228" from-port="0" to-layer="1230" to-port="0" />
		<edge from-layer="1229" from-port="0" to-layer="1235" to-port="0" />
		<edge from-layer="1229" from-port="0" to-layer="1236" to-port="0" />
		<edge from-layer="1230" from-port="1" to-layer="1236" to-port="1" />
		<edge from-layer="1231" from-port="1" to-layer="1232" to-port="0" />
		<edge from-layer="1232" from-port="1" to-layer="1234" to-port="0" />
		<edge from-layer="1232" from-port="1" to-layer="1243" to-port="0" />
		<edge from-layer="1233" from-port="0" to-layer="1234" to-port="1" />
		<edge from-layer="1234" from-port="2" to-layer="1235" to-port="1" />
		<edge from-layer="1235" from-port="2" to-layer="1236" to-port="2" />
		<edge from-layer="1236" from-port="3" to-layer="1237" to-port="1" />
		<edge from-layer="1237" from-port="2" to-layer="1238" to-port="1" />
		<edge from-layer="1238" from-port="2" to-layer="1247" to-port="0" />
		<edge from-layer="1239" from-port="0" to-layer="1241" to-port="0" />
		<edge from-layer="1239" from-port="0" to-layer="1246" to-port="0" />
		<edge from-layer="1240" from-port="0" to-layer="1245" to-port="0" />
		<edge from-layer="1240" from-port="0" to-layer="1244" to-port="0" />
		<edge from-layer="1241" from-port="1" to-layer="1245" to-port="1" />
		<edge from-layer="1242" from-port="0" to-layer="1243" to-port="1" />
		<edge from-layer="1243" from-port="2" to-layer="1244" to-port="1" />
		<edge from-layer="1244" from-port="2" to-layer="1245" to-port="2" />
		<edge from-layer="1245" from-port="3" to-layer="1246" to-port="1" />
		<edge from-layer="1246" from-port="2" to-layer="1247" to-port="1" />
		<edge from-layer="1247" from-port="2" to-layer="1249" to-port="0" />
		<edge from-layer="1248" from-port="1" to-layer="1249" to-port="1" />
		<edge from-layer="1249" from-port="2" to-layer="1251" to-port="0" />
		<edge from-layer="1250" from-port="0" to-layer="1251" to-port="1" />
		<edge from-layer="1251" from-port="2" to-layer="1253" to-port="0" />
		<edge from-layer="1252" from-port="0" to-layer="1253" to-port="1" />
		<edge from-layer="1253" from-port="2" to-layer="1254" to-port="0" />
		<edge from-layer="1254" from-port="1" to-layer="1255" to-port="1" />
		<edge from-layer="1255" from-port="2" to-layer="1256" to-port="0" />
		<edge from-layer="1255" from-port="2" to-layer="1266" to-port="0" />
		<edge from-layer="1256" from-port="1" to-layer="1263" to-port="0" />
		<edge from-layer="1257" from-port="0" to-layer="1260" to-port="0" />
		<edge from-layer="1257" from-port="0" to-layer="1263" to-port="1" />
		<edge from-layer="1258" from-port="0" to-layer="1263" to-port="2" />
		<edge from-layer="1259" from-port="0" to-layer="1261" to-port="0" />
		<edge from-layer="1260" from-port="1" to-layer="1261" to-port="1" />
		<edge from-layer="1261" from-port="2" to-layer="1263" to-port="3" />
		<edge from-layer="1262" from-port="0" to-layer="1263" to-port="4" />
		<edge from-layer="1263" from-port="5" to-layer="1265" to-port="0" />
		<edge from-layer="1264" from-port="0" to-layer="1265" to-port="1" />
		<edge from-layer="1265" from-port="2" to-layer="1266" to-port="1" />
		<edge from-layer="1266" from-port="2" to-layer="1268" to-port="0" />
		<edge from-layer="1267" from-port="0" to-layer="1268" to-port="1" />
		<edge from-layer="1268" from-port="2" to-layer="1382" to-port="0" />
		<edge from-layer="1268" from-port="2" to-layer="1384" to-port="0" />
		<edge from-layer="1268" from-port="2" to-layer="1304" to-port="1" />
		<edge from-layer="1269" from-port="0" to-layer="1273" to-port="1" />
		<edge from-layer="1270" from-port="0" to-layer="1273" to-port="2" />
		<edge from-layer="1271" from-port="0" to-layer="1273" to-port="3" />
		<edge from-layer="1272" from-port="0" to-layer="1273" to-port="4" />
		<edge from-layer="1273" from-port="5" to-layer="1274" to-port="0" />
		<edge from-layer="1274" from-port="2" to-layer="1276" to-port="0" />
		<edge from-layer="1274" from-port="2" to-layer="1299" to-port="0" />
		<edge from-layer="1275" from-port="0" to-layer="1276" to-port="1" />
		<edge from-layer="1276" from-port="2" to-layer="1278" to-port="0" />
		<edge from-layer="1277" from-port="0" to-layer="1278" to-port="1" />
		<edge from-layer="1278" from-port="2" to-layer="1282" to-port="0" />
		<edge from-layer="1278" from-port="2" to-layer="1289" to-port="0" />
		<edge from-layer="1279" from-port="0" to-layer="1288" to-port="0" />
		<edge from-layer="1279" from-port="0" to-layer="1281" to-port="0" />
		<edge from-layer="1280" from-port="0" to-layer="1286" to-port="0" />
		<edge from-layer="1280" from-port="0" to-layer="1287" to-port="0" />
		<edge from-layer="1281" from-port="1" to-layer="1287" to-port="1" />
		<edge from-layer="1282" from-port="1" to-layer="1283" to-port="0" />
		<edge from-layer="1283" from-port="1" to-layer="1285" to-port="0" />
		<edge from-layer="1283" from-port="1" to-layer="1294" to-port="0" />
		<edge from-layer="1284" from-port="0" to-layer="1285" to-port="1" />
		<edge from-layer="1285" from-port="2" to-layer="1286" to-port="1" />
		<edge from-layer="1286" from-port="2" to-layer="1287" to-port="2" />
		<edge from-layer="1287" from-port="3" to-layer="1288" to-port="1" />
		<edge from-layer="1288" from-port="2" to-layer="1289" to-port="1" />
		<edge from-layer="1289" from-port="2" to-layer="1298" to-port="0" />
		<edge from-layer="1290" from-port="0" to-layer="1297" to-port="0" />
		<edge from-layer="1290" from-port="0" to-layer="1292" to-port="0" />
		<edge from-layer="1291" from-port="0" to-layer="1296" to-port="0" />
		<edge from-layer="1291" from-port="0" to-layer="1295" to-port="0" />
		<edge from-layer="1292" from-port="1" to-layer="1296" to-port="1" />
		<edge from-layer="1293" from-port="0" to-layer="1294" to-port="1" />
		<edge from-layer="1294" from-port="2" to-layer="1295" to-port="1" />
		<edge from-layer="1295" from-port="2" to-layer="1296" to-port="2" />
		<edge from-layer="1296" from-port="3" to-layer="1297" to-port="1" />
		<edge from-layer="1297" from-port="2" to-layer="1298" to-port="1" />
		<edge from-layer="1298" from-port="2" to-layer="1300" to-port="0" />
		<edge from-layer="1299" from-port="1" to-layer="1300" to-port="1" />
		<edge from-layer="1300" from-port="2" to-layer="1301" to-port="0" />
		<edge from-layer="1301" from-port="2" to-layer="1302" to-port="0" />
		<edge from-layer="1302" from-port="2" to-layer="1303" to-port="0" />
		<edge from-layer="1303" from-port="1" to-layer="1304" to-port="0" />
		<edge from-layer="1304" from-port="2" to-layer="1309" to-port="0" />
		<edge from-layer="1305" from-port="0" to-layer="1309" to-port="1" />
		<edge from-layer="1306" from-port="0" to-layer="1309" to-port="2" />
		<edge from-layer="1307" from-port="0" to-layer="1309" to-port="3" />
		<edge from-layer="1308" from-port="0" to-layer="1309" to-port="4" />
		<edge from-layer="1309" from-port="5" to-layer="1314" to-port="0" />
		<edge from-layer="1310" from-port="0" to-layer="1311" to-port="0" />
		<edge from-layer="1311" from-port="1" to-layer="1313" to-port="0" />
		<edge from-layer="1312" from-port="0" to-layer="1313" to-port="1" />
		<edge from-layer="1313" from-port="2" to-layer="1314" to-port="1" />
		<edge from-layer="1313" from-port="2" to-layer="1391" to-port="1" />
		<edge from-layer="1314" from-port="2" to-layer="1316" to-port="0" />
		<edge from-layer="1314" from-port="2" to-layer="1339" to-port="0" />
		<edge from-layer="1315" from-port="0" to-layer="1316" to-port="1" />
		<edge from-layer="1316" from-port="2" to-layer="1318" to-port="0" />
		<edge from-layer="1317" from-port="0" to-layer="1318" to-port="1" />
		<edge from-layer="1318" from-port="2" to-layer="1322" to-port="0" />
		<edge from-layer="1318" from-port="2" to-layer="1329" to-port="0" />
		<edge from-layer="1319" from-port="0" to-layer="1321" to-port="0" />
		<edge from-layer="1319" from-port="0" to-layer="1328" to-port="0" />
		<edge from-layer="1320" from-port="0" to-layer="1326" to-port="0" />
		<edge from-layer="1320" from-port="0" to-layer="1327" to-port="0" />
		<edge from-layer="1321" from-port="1" to-layer="1327" to-port="1" />
		<edge from-layer="1322" from-port="1" to-layer="1323" to-port="0" />
		<edge from-layer="1323" from-port="1" to-layer="1334" to-port="0" />
		<edge from-layer="1323" from-port="1" to-layer="1325" to-port="0" />
		<edge from-layer="1324" from-port="0" to-layer="1325" to-port="1" />
		<edge from-layer="1325" from-port="2" to-layer="1326" to-port="1" />
		<edge from-layer="1326" from-port="2" to-layer="1327" to-port="2" />
		<edge from-layer="1327" from-port="3" to-layer="1328" to-port="1" />
		<edge from-layer="1328" from-port="2" to-layer="1329" to-port="1" />
		<edge from-layer="1329" from-port="2" to-layer="1338" to-port="0" />
		<edge from-layer="1330" from-port="0" to-layer="1337" to-port="0" />
		<edge from-layer="1330" from-port="0" to-layer="1332" to-port="0" />
		<edge from-layer="1331" from-port="0" to-layer="1336" to-port="0" />
		<edge from-layer="1331" from-port="0" to-layer="1335" to-port="0" />
		<edge from-layer="1332" from-port="1" to-layer="1336" to-port="1" />
		<edge from-layer="1333" from-port="0" to-layer="1334" to-port="1" />
		<edge from-layer="1334" from-port="2" to-layer="1335" to-port="1" />
		<edge from-layer="1335" from-port="2" to-layer="1336" to-port="2" />
		<edge from-layer="1336" from-port="3" to-layer="1337" to-port="1" />
		<edge from-layer="1337" from-port="2" to-layer="1338" to-port="1" />
		<edge from-layer="1338" from-port="2" to-layer="1340" to-port="0" />
		<edge from-layer="1339" from-port="1" to-layer="1340" to-port="1" />
		<edge from-layer="1340" from-port="2" to-layer="1342" to-port="0" />
		<edge from-layer="1341" from-port="0" to-layer="1418" to-port="1" />
		<edge from-layer="1341" from-port="0" to-layer="1342" to-port="1" />
		<edge from-layer="1342" from-port="2" to-layer="1344" to-port="0" />
		<edge from-layer="1343" from-port="0" to-layer="1419" to-port="1" />
		<edge from-layer="1343" from-port="0" to-layer="1344" to-port="1" />
		<edge from-layer="1344" from-port="2" to-layer="1345" to-port="0" />
		<edge from-layer="1345" from-port="1" to-layer="1347" to-port="0" />
		<edge from-layer="1346" from-port="0" to-layer="1347" to-port="1" />
		<edge from-layer="1347" from-port="2" to-layer="1348" to-port="0" />
		<edge from-layer="1347" from-port="2" to-layer="1358" to-port="0" />
		<edge from-layer="1348" from-port="1" to-layer="1355" to-port="0" />
		<edge from-layer="1349" from-port="0" to-layer="1355" to-port="1" />
		<edge from-layer="1349" from-port="0" to-layer="1352" to-port="0" />
		<edge from-layer="1350" from-port="0" to-layer="1355" to-port="2" />
		<edge from-layer="1351" from-port="0" to-layer="1353" to-port="0" />
		<edge from-layer="1352" from-port="1" to-layer="1353" to-port="1" />
		<edge from-layer="1353" from-port="2" to-layer="1355" to-port="3" />
		<edge from-layer="1354" from-port="0" to-layer="1355" to-port="4" />
		<edge from-layer="1355" from-port="5" to-layer="1357" to-port="0" />
		<edge from-layer="1356" from-port="0" to-layer="1357" to-port="1" />
		<edge from-layer="1357" from-port="2" to-layer="1358" to-port="1" />
		<edge from-layer="1358" from-port="2" to-layer="1360" to-port="0" />
		<edge from-layer="1359" from-port="0" to-layer="1360" to-port="1" />
		<edge from-layer="1360" from-port="2" to-layer="1361" to-port="0" />
		<edge from-layer="1361" from-port="1" to-layer="1362" to-port="0" />
		<edge from-layer="1362" from-port="1" to-layer="1363" to-port="0" />
		<edge from-layer="1363" from-port="1" to-layer="1365" to-port="0" />
		<edge from-layer="1364" from-port="0" to-layer="1365" to-port="1" />
		<edge from-layer="1365" from-port="2" to-layer="1367" to-port="0" />
		<edge from-layer="1366" from-port="0" to-layer="1367" to-port="1" />
		<edge from-layer="1367" from-port="2" to-layer="1369" to-port="0" />
		<edge from-layer="1368" from-port="0" to-layer="1369" to-port="1" />
		<edge from-layer="1369" from-port="2" to-layer="1374" to-port="0" />
		<edge from-layer="1370" from-port="0" to-layer="1374" to-port="1" />
		<edge from-layer="1371" from-port="0" to-layer="1374" to-port="2" />
		<edge from-layer="1372" from-port="0" to-layer="1374" to-port="3" />
		<edge from-layer="1373" from-port="0" to-layer="1374" to-port="4" />
		<edge from-layer="1374" from-port="5" to-layer="1379" to-port="0" />
		<edge from-layer="1375" from-port="0" to-layer="1376" to-port="0" />
		<edge from-layer="1376" from-port="1" to-layer="1378" to-port="0" />
		<edge from-layer="1377" from-port="0" to-layer="1378" to-port="1" />
		<edge from-layer="1378" from-port="2" to-layer="1379" to-port="1" />
		<edge from-layer="1379" from-port="2" to-layer="1381" to-port="0" />
		<edge from-layer="1380" from-port="0" to-layer="1381" to-port="1" />
		<edge from-layer="1381" from-port="2" to-layer="1383" to-port="0" />
		<edge from-layer="1382" from-port="1" to-layer="1383" to-port="1" />
		<edge from-layer="1383" from-port="2" to-layer="1384" to-port="1" />
		<edge from-layer="1384" from-port="2" to-layer="1385" to-port="1" />
		<edge from-layer="1385" from-port="2" to-layer="1390" to-port="0" />
		<edge from-layer="1386" from-port="0" to-layer="1390" to-port="1" />
		<edge from-layer="1387" from-port="0" to-layer="1390" to-port="2" />
		<edge from-layer="1388" from-port="0" to-layer="1390" to-port="3" />
		<edge from-layer="1389" from-port="0" to-layer="1390" to-port="4" />
		<edge from-layer="1390" from-port="5" to-layer="1391" to-port="0" />
		<edge from-layer="1391" from-port="2" to-layer="1416" to-port="0" />
		<edge from-layer="1391" from-port="2" to-layer="1393" to-port="0" />
		<edge from-layer="1392" from-port="0" to-layer="1393" to-port="1" />
		<edge from-layer="1393" from-port="2" to-layer="1395" to-port="0" />
		<edge from-layer="1394" from-port="0" to-layer="1395" to-port="1" />
		<edge from-layer="1395" from-port="2" to-layer="1406" to-port="0" />
		<edge from-layer="1395" from-port="2" to-layer="1399" to-port="0" />
		<edge from-layer="1396" from-port="0" to-layer="1405" to-port="0" />
		<edge from-layer="1396" from-port="0" to-layer="1398" to-port="0" />
		<edge from-layer="1397" from-port="0" to-layer="1403" to-port="0" />
		<edge from-layer="1397" from-port="0" to-layer="1404" to-port="0" />
		<edge from-layer="1398" from-port="1" to-layer="1404" to-port="1" />
		<edge from-layer="1399" from-port="1" to-layer="1400" to-port="0" />
		<edge from-layer="1400" from-port="1" to-layer="1402" to-port="0" />
		<edge from-layer="1400" from-port="1" to-layer="1411" to-port="0" />
		<edge from-layer="1401" from-port="0" to-layer="1402" to-port="1" />
		<edge from-layer="1402" from-port="2" to-layer="1403" to-port="1" />
		<edge from-layer="1403" from-port="2" to-layer="1404" to-port="2" />
		<edge from-layer="1404" from-port="3" to-layer="1405" to-port="1" />
		<edge from-layer="1405" from-port="2" to-layer="1406" to-port="1" />
		<edge from-layer="1406" from-port="2" to-layer="1415" to-port="0" />
		<edge from-layer="1407" from-port="0" to-layer="1414" to-port="0" />
		<edge from-layer="1407" from-port="0" to-layer="1409" to-port="0" />
		<edge from-layer="1408" from-port="0" to-layer="1413" to-port="0" />
		<edge from-layer="1408" from-port="0" to-layer="1412" to-port="0" />
		<edge from-layer="1409" from-port="1" to-layer="1413" to-port="1" />
		<edge from-layer="1410" from-port="0" to-layer="1411" to-port="1" />
		<edge from-layer="1411" from-port="2" to-layer="1412" to-port="1" />
		<edge from-layer="1412" from-port="2" to-layer="1413" to-port="2" />
		<edge from-layer="1413" from-port="3" to-layer="1414" to-port="1" />
		<edge from-layer="1414" from-port="2" to-layer="1415" to-port="1" />
		<edge from-layer="1415" from-port="2" to-layer="1417" to-port="0" />
		<edge from-layer="1416" from-port="1" to-layer="1417" to-port="1" />
		<edge from-layer="1417" from-port="2" to-layer="1418" to-port="0" />
		<edge from-layer="1418" from-port="2" to-layer="1419" to-port="0" />
		<edge from-layer="1419" from-port="2" to-layer="1420" to-port="0" />
		<edge from-layer="1420" from-port="1" to-layer="1425" to-port="0" />
		<edge from-layer="1421" from-port="0" to-layer="1425" to-port="1" />
		<edge from-layer="1422" from-port="0" to-layer="1425" to-port="2" />
		<edge from-layer="1423" from-port="0" to-layer="1425" to-port="3" />
		<edge from-layer="1424" from-port="0" to-layer="1425" to-port="4" />
		<edge from-layer="1425" from-port="5" to-layer="1430" to-port="0" />
		<edge from-layer="1426" from-port="0" to-layer="1427" to-port="0" />
		<edge from-layer="1427" from-port="1" to-layer="1429" to-port="0" />
		<edge from-layer="1428" from-port="0" to-layer="1429" to-port="1" />
		<edge from-layer="1429" from-port="2" to-layer="1430" to-port="1" />
		<edge from-layer="1430" from-port="2" to-layer="1432" to-port="0" />
		<edge from-layer="1430" from-port="2" to-layer="1455" to-port="0" />
		<edge from-layer="1431" from-port="0" to-layer="1432" to-port="1" />
		<edge from-layer="1432" from-port="2" to-layer="1434" to-port="0" />
		<edge from-layer="1433" from-port="0" to-layer="1434" to-port="1" />
		<edge from-layer="1434" from-port="2" to-layer="1438" to-port="0" />
		<edge from-layer="1434" from-port="2" to-layer="1445" to-port="0" />
		<edge from-layer="1435" from-port="0" to-layer="1437" to-port="0" />
		<edge from-layer="1435" from-port="0" to-layer="1444" to-port="0" />
		<edge from-layer="1436" from-port="0" to-layer="1442" to-port="0" />
		<edge from-layer="1436" from-port="0" to-layer="1443" to-port="0" />
		<edge from-layer="1437" from-port="1" to-layer="1443" to-port="1" />
		<edge from-layer="1438" from-port="1" to-layer="1439" to-port="0" />
		<edge from-layer="1439" from-port="1" to-layer="1441" to-port="0" />
		<edge from-layer="1439" from-port="1" to-layer="1450" to-port="0" />
		<edge from-layer="1440" from-port="0" to-layer="1441" to-port="1" />
		<edge from-layer="1441" from-port="2" to-layer="1442" to-port="1" />
		<edge from-layer="1442" from-port="2" to-layer="1443" to-port="2" />
		<edge from-layer="1443" from-port="3" to-layer="1444" to-port="1" />
		<edge from-layer="1444" from-port="2" to-layer="1445" to-port="1" />
		<edge from-layer="1445" from-port="2" to-layer="1454" to-port="0" />
		<edge from-layer="1446" from-port="0" to-layer="1448" to-port="0" />
		<edge from-layer="1446" from-port="0" to-layer="1453" to-port="0" />
		<edge from-layer="1447" from-port="0" to-layer="1452" to-port="0" />
		<edge from-layer="1447" from-port="0" to-layer="1451" to-port="0" />
		<edge from-layer="1448" from-port="1" to-layer="1452" to-port="1" />
		<edge from-layer="1449" from-port="0" to-layer="1450" to-port="1" />
		<edge from-layer="1450" from-port="2" to-layer="1451" to-port="1" />
		<edge from-layer="1451" from-port="2" to-layer="1452" to-port="2" />
		<edge from-layer="1452" from-port="3" to-layer="1453" to-port="1" />
		<edge from-layer="1453" from-port="2" to-layer="1454" to-port="1" />
		<edge from-layer="1454" from-port="2" to-layer="1456" to-port="0" />
		<edge from-layer="1455" from-port="1" to-layer="1456" to-port="1" />
		<edge from-layer="1456" from-port="2" to-layer="1458" to-port="0" />
		<edge from-layer="1457" from-port="0" to-layer="1458" to-port="1" />
		<edge from-layer="1458" from-port="2" to-layer="1460" to-port="0" />
		<edge from-layer="1459" from-port="0" to-layer="1460" to-port="1" />
		<edge from-layer="1460" from-port="2" to-layer="1461" to-port="0" />
		<edge from-layer="1461" from-port="1" to-layer="1466" to-port="0" />
		<edge from-layer="1462" from-port="0" to-layer="1466" to-port="1" />
		<edge from-layer="1463" from-port="0" to-layer="1466" to-port="2" />
		<edge from-layer="1464" from-port="0" to-layer="1466" to-port="3" />
		<edge from-layer="1465" from-port="0" to-layer="1466" to-port="4" />
		<edge from-layer="1466" from-port="5" to-layer="1471" to-port="0" />
		<edge from-layer="1467" from-port="0" to-layer="1468" to-port="0" />
		<edge from-layer="1468" from-port="1" to-layer="1470" to-port="0" />
		<edge from-layer="1469" from-port="0" to-layer="1470" to-port="1" />
		<edge from-layer="1470" from-port="2" to-layer="1471" to-port="1" />
		<edge from-layer="1471" from-port="2" to-layer="1473" to-port="0" />
		<edge from-layer="1471" from-port="2" to-layer="1496" to-port="0" />
		<edge from-layer="1472" from-port="0" to-layer="1473" to-port="1" />
		<edge from-layer="1473" from-port="2" to-layer="1475" to-port="0" />
		<edge from-layer="1474" from-port="0" to-layer="1475" to-port="1" />
		<edge from-layer="1475" from-port="2" to-layer="1479" to-port="0" />
		<edge from-layer="1475" from-port="2" to-layer="1486" to-port="0" />
		<edge from-layer="1476" from-port="0" to-layer="1478" to-port="0" />
		<edge from-layer="1476" from-port="0" to-layer="1485" to-port="0" />
		<edge from-layer="1477" from-port="0" to-layer="1483" to-port="0" />
		<edge from-layer="1477" from-port="0" to-layer="1484" to-port="0" />
		<edge from-layer="1478" from-port="1" to-layer="1484" to-port="1" />
		<edge from-layer="1479" from-port="1" to-layer="1480" to-port="0" />
		<edge from-layer="1480" from-port="1" to-layer="1491" to-port="0" />
		<edge from-layer="1480" from-port="1" to-layer="1482" to-port="0" />
		<edge from-layer="1481" from-port="0" to-layer="1482" to-port="1" />
		<edge from-layer="1482" from-port="2" to-layer="1483" to-port="1" />
		<edge from-layer="1483" from-port="2" to-layer="1484" to-port="2" />
		<edge from-layer="1484" from-port="3" to-layer="1485" to-port="1" />
		<edge from-layer="1485" from-port="2" to-layer="1486" to-port="1" />
		<edge from-layer="1486" from-port="2" to-layer="1495" to-port="0" />
		<edge from-layer="1487" from-port="0" to-layer="1489" to-port="0" />
		<edge from-layer="1487" from-port="0" to-layer="1494" to-port="0" />
		<edge from-layer="1488" from-port="0" to-layer="1492" to-port="0" />
		<edge from-layer="1488" from-port="0" to-layer="1493" to-port="0" />
		<edge from-layer="1489" from-port="1" to-layer="1493" to-port="1" />
		<edge from-layer="1490" from-port="0" to-layer="1491" to-port="1" />
		<edge from-layer="1491" from-port="2" to-layer="1492" to-port="1" />
		<edge from-layer="1492" from-port="2" to-layer="1493" to-port="2" />
		<edge from-layer="1493" from-port="3" to-layer="1494" to-port="1" />
		<edge from-layer="1494" from-port="2" to-layer="1495" to-port="1" />
		<edge from-layer="1495" from-port="2" to-layer="1497" to-port="0" />
		<edge from-layer="1496" from-port="1" to-layer="1497" to-port="1" />
		<edge from-layer="1497" from-port="2" to-layer="1499" to-port="0" />
		<edge from-layer="1498" from-port="0" to-layer="1499" to-port="1" />
		<edge from-layer="1499" from-port="2" to-layer="1501" to-port="0" />
		<edge from-layer="1500" from-port="0" to-layer="1501" to-port="1" />
		<edge from-layer="1501" from-port="2" to-layer="1502" to-port="0" />
		<edge from-layer="1502" from-port="1" to-layer="1504" to-port="0" />
		<edge from-layer="1503" from-port="0" to-layer="1504" to-port="1" />
		<edge from-layer="1504" from-port="2" to-layer="1505" to-port="0" />
		<edge from-layer="1505" from-port="1" to-layer="1507" to-port="0" />
		<edge from-layer="1505" from-port="1" to-layer="1513" to-port="0" />
		<edge from-layer="1506" from-port="0" to-layer="1507" to-port="1" />
		<edge from-layer="1507" from-port="2" to-layer="1509" to-port="0" />
		<edge from-layer="1508" from-port="0" to-layer="1509" to-port="1" />
		<edge from-layer="1509" from-port="2" to-layer="1510" to-port="0" />
		<edge from-layer="1510" from-port="1" to-layer="1511" to-port="0" />
		<edge from-layer="1511" from-port="1" to-layer="1518" to-port="0" />
		<edge from-layer="1512" from-port="0" to-layer="1513" to-port="1" />
		<edge from-layer="1513" from-port="3" to-layer="1515" to-port="0" />
		<edge from-layer="1514" from-port="0" to-layer="1515" to-port="1" />
		<edge from-layer="1515" from-port="2" to-layer="1516" to-port="0" />
		<edge from-layer="1516" from-port="1" to-layer="1517" to-port="0" />
	</edges>
	<rt_info>
		<info name="OpenVINO Runtime" value="2026.5.0-23836-f36b4c17f38-releases/2026/5" />
		<framework>
			<m2occ.config value="{&quot;backbone_depth&quot;: 18, &quot;backbone_style&quot;: &quot;torchvision&quot;, &quot;backbone_width&quot;: 64, &quot;camera_names&quot;: [&quot;CAM_FRONT&quot;, &quot;CAM_FRONT_RIGHT&quot;, &quot;CAM_FRONT_LEFT&quot;, &quot;CAM_BACK&quot;, &quot;CAM_BACK_LEFT&quot;, &quot;CAM_BACK_RIGHT&quot;], &quot;dcn_stages&quot;: [false, false, true, true], &quot;encoder_layers&quot;: [1, 2], &quot;fmm&quot;: {&quot;ema_lambda&quot;: 0.1, &quot;num_prototypes&quot;: 3, &quot;temperature&quot;: 0.1}, &quot;fmm_at&quot;: &quot;encoder&quot;, &quot;fmm_mode&quot;: &quot;single&quot;, &quot;fpn_channels&quot;: 64, &quot;fpn_strides&quot;: [8, 16], &quot;image_height&quot;: 160, &quot;image_width&quot;: 288, &quot;input_fit&quot;: &quot;resize&quot;, &quot;lifting_style&quot;: &quot;m2occ&quot;, &quot;mmr&quot;: {&quot;blocks&quot;: 3, &quot;dim&quot;: 96, &quot;heads&quot;: 4, &quot;layer_scale_init&quot;: 0.1, &quot;loss_weight&quot;: 1.0, &quot;mlp_ratio&quot;: 4.0, &quot;strip_skip&quot;: true}, &quot;name&quot;: &quot;small&quot;, &quot;num_heads&quot;: 4, &quot;num_points&quot;: [4, 4], &quot;out_dim&quot;: 24, &quot;pc_range&quot;: [-50.0, -50.0, -5.0, 50.0, 50.0, 3.0], &quot;use_fmm&quot;: true, &quot;use_mmr&quot;: true, &quot;volume_dims&quot;: [48, 96], &quot;volume_sizes&quot;: [[50, 50, 4], [25, 25, 2]]}" />
			<m2occ.stage value="decoder" />
		</framework>
		<nncf>
			<friendly_names_were_updated value="True" />
			<quantization>
				<advanced_parameters value="{}" />
				<fast_bias_correction value="True" />
				<ignored_scope>
					<names value="['/head/final_classifier/Conv', 'model.head.final_classifier.weight', '/head/classifiers.0/Conv', 'model.head.classifiers.0.weight', '/head/classifiers.1/Conv', 'model.head.classifiers.1.weight']" />
					<types value="['Add', 'Broadcast', 'Concat', 'Constant', 'Convert', 'Divide', 'Einsum', 'Equal', 'Gather', 'GatherElements', 'Greater', 'GridSample', 'Less', 'LogicalAnd', 'MVN', 'Maximum', 'Minimum', 'Multiply', 'Pad', 'Parameter', 'Range', 'ReduceMax', 'ReduceSum', 'Relu', 'Reshape', 'Result', 'Round', 'Select', 'ShapeOf', 'Slice', 'Softmax', 'Split', 'Squeeze', 'Subtract', 'TopK', 'Transpose', 'Unsqueeze']" />
				</ignored_scope>
				<model_type value="None" />
				<preset value="mixed" />
				<subset_size value="24" />
				<target_device value="ANY" />
			</quantization>
			<version value="3.4.0" />
		</nncf>
	</rt_info>
</net>
