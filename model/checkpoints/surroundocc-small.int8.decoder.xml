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
		<layer id="8" name="Constant_13665" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="9" name="Multiply_13668" type="Multiply" version="opset1">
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
		<layer id="10" name="Constant_13666" type="Const" version="opset1">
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
		<layer id="12" name="Multiply_13669" type="Multiply" version="opset1">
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
		<layer id="17" name="Constant_13674" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="18" name="Multiply_13677" type="Multiply" version="opset1">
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
		<layer id="19" name="Constant_13675" type="Const" version="opset1">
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
		<layer id="21" name="Multiply_13678" type="Multiply" version="opset1">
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
		<layer id="27" name="Constant_13687" type="Const" version="opset1">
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
		<layer id="39" name="Constant_13806" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="40" name="ShapeOf_13807" type="ShapeOf" version="opset3">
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
		<layer id="41" name="Broadcast_13808" type="Broadcast" version="opset3">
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
		<layer id="47" name="Constant_13816" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="48" name="ShapeOf_13817" type="ShapeOf" version="opset3">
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
		<layer id="49" name="Broadcast_13818" type="Broadcast" version="opset3">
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
		<layer id="59" name="Constant_101276" type="Const" version="opset1">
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
		<layer id="60" name="Convert_101277" type="Convert" version="opset1">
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
		<layer id="61" name="Constant_101278" type="Const" version="opset1">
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
		<layer id="65" name="Constant_13831" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="66" name="ShapeOf_13837" type="ShapeOf" version="opset3">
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
		<layer id="67" name="ShapeOf_13829" type="ShapeOf" version="opset3">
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
		<layer id="68" name="ShapeOf_13830" type="ShapeOf" version="opset3">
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
		<layer id="69" name="Constant_13832" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="70" name="Subtract_13833" type="Subtract" version="opset1">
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
		<layer id="71" name="Broadcast_13834" type="Broadcast" version="opset3">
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
		<layer id="72" name="Concat_13838" type="Concat" version="opset1">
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
		<layer id="73" name="Reshape_13839" type="Reshape" version="opset1">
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
		<layer id="78" name="Constant_13847" type="Const" version="opset1">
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
		<layer id="89" name="Constant_13857" type="Const" version="opset1">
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
		<layer id="94" name="Constant_13865" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="95" name="Split_13866" type="Split" version="opset1">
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
		<layer id="96" name="Constant_13864" type="Const" version="opset1">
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
		<layer id="98" name="Constant_13873" type="Const" version="opset1">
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
		<layer id="102" name="Constant_463" type="Const" version="opset1">
			<data element_type="f32" shape="1250, 4" offset="541368" size="20000" />
			<output>
				<port id="0" precision="FP32" names="onnx::Einsum_582">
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
		<layer id="105" name="Constant_13626" type="Const" version="opset1">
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
		<layer id="114" name="Constant_13637" type="Const" version="opset1">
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
		<layer id="116" name="Maximum_13638" type="Maximum" version="opset1">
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
		<layer id="124" name="Constant_13645" type="Const" version="opset1">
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
		<layer id="127" name="/encoders.1/GreaterOrEqual" type="GreaterEqual" version="opset1">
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
				<port id="2" precision="BOOL" names="/encoders.1/GreaterOrEqual_output_0">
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
		<layer id="129" name="/encoders.1/LessOrEqual" type="LessEqual" version="opset1">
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
				<port id="2" precision="BOOL" names="/encoders.1/LessOrEqual_output_0">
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
		<layer id="132" name="Constant_13652" type="Const" version="opset1">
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
		<layer id="135" name="/encoders.1/GreaterOrEqual_1" type="GreaterEqual" version="opset1">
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
				<port id="2" precision="BOOL" names="/encoders.1/GreaterOrEqual_1_output_0">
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
		<layer id="138" name="/encoders.1/LessOrEqual_1" type="LessEqual" version="opset1">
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
				<port id="2" precision="BOOL" names="/encoders.1/LessOrEqual_1_output_0">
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
		<layer id="150" name="Constant_13705" type="Const" version="opset1">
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
		<layer id="160" name="Constant_13713" type="Const" version="opset1">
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
		<layer id="173" name="onnx::MatMul_1497" type="Const" version="opset1">
			<data element_type="f32" shape="96, 32" offset="561704" size="12288" />
			<output>
				<port id="0" precision="FP32" names="onnx::MatMul_1497">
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
		<layer id="181" name="Constant_13753" type="Const" version="opset1">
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
		<layer id="190" name="Constant_13775" type="Const" version="opset1">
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
		<layer id="200" name="Constant_13782" type="Const" version="opset1">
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
		<layer id="209" name="Constant_13793" type="Const" version="opset1">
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
		<layer id="215" name="onnx::MatMul_1505" type="Const" version="opset1">
			<data element_type="f32" shape="96, 16" offset="574208" size="6144" />
			<output>
				<port id="0" precision="FP32" names="onnx::MatMul_1505">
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
		<layer id="223" name="Constant_13731" type="Const" version="opset1">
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
		<layer id="225" name="Constant_302" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::ReduceSum_260">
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
		<layer id="227" name="Maximum_13732" type="Maximum" version="opset1">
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
		<layer id="240" name="Constant_13800" type="Const" version="opset1">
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
		<layer id="245" name="Constant_403" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::ReduceSum_466">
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
		<layer id="249" name="Constant_13885" type="Const" version="opset1">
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
		<layer id="258" name="Constant_101280" type="Const" version="opset1">
			<data element_type="i8" shape="96, 96" offset="580568" size="9216" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="259" name="Convert_101281" type="Convert" version="opset1">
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
		<layer id="260" name="Constant_101282" type="Const" version="opset1">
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
		<layer id="271" name="Constant_13904" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="272" name="Constant_13903" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="273" name="Constant_13902" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="274" name="Range_13905" type="Range" version="opset4">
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
		<layer id="275" name="MVN_13906" type="MVN" version="opset6">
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
		<layer id="277" name="Multiply_13914" type="Multiply" version="opset1">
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
				<port id="0" precision="FP32">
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
		<layer id="287" name="Constant_101284" type="Const" version="opset1">
			<data element_type="i8" shape="96, 192" offset="592120" size="18432" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="288" name="Convert_101285" type="Convert" version="opset1">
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
		<layer id="289" name="Constant_101286" type="Const" version="opset1">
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
		<layer id="299" name="Constant_101288" type="Const" version="opset1">
			<data element_type="i8" shape="192, 96" offset="611324" size="18432" />
			<output>
				<port id="0" precision="I8">
					<dim>192</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="300" name="Convert_101289" type="Convert" version="opset1">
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
		<layer id="301" name="Constant_101290" type="Const" version="opset1">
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
		<layer id="306" name="Constant_13930" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="307" name="Constant_13929" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="308" name="Constant_13928" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="309" name="Range_13931" type="Range" version="opset4">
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
		<layer id="310" name="MVN_13932" type="MVN" version="opset6">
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
		<layer id="312" name="Multiply_13940" type="Multiply" version="opset1">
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
		<layer id="315" name="Constant_13942" type="Const" version="opset1">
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
		<layer id="324" name="Constant_101292" type="Const" version="opset1">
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
		<layer id="325" name="Convert_101293" type="Convert" version="opset1">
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
		<layer id="326" name="Constant_101294" type="Const" version="opset1">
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
		<layer id="331" name="Constant_13953" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="332" name="MVN_13954" type="MVN" version="opset6">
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
		<layer id="334" name="Constant_13957" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="335" name="ShapeOf_13963" type="ShapeOf" version="opset3">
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
		<layer id="336" name="ShapeOf_13955" type="ShapeOf" version="opset3">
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
		<layer id="337" name="ShapeOf_13956" type="ShapeOf" version="opset3">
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
		<layer id="338" name="Constant_13958" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="339" name="Subtract_13959" type="Subtract" version="opset1">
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
		<layer id="340" name="Broadcast_13960" type="Broadcast" version="opset3">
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
		<layer id="341" name="Concat_13964" type="Concat" version="opset1">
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
		<layer id="342" name="Reshape_13965" type="Reshape" version="opset1">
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
		<layer id="343" name="Multiply_13966" type="Multiply" version="opset1">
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
		<layer id="345" name="Constant_13967" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="346" name="ShapeOf_13973" type="ShapeOf" version="opset3">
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
		<layer id="347" name="Constant_13968" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="348" name="Subtract_13969" type="Subtract" version="opset1">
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
		<layer id="349" name="Broadcast_13970" type="Broadcast" version="opset3">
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
		<layer id="350" name="Concat_13974" type="Concat" version="opset1">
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
		<layer id="351" name="Reshape_13975" type="Reshape" version="opset1">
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
		<layer id="355" name="onnx::Mul_1593" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="880352" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1593">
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
		<layer id="357" name="onnx::Add_1594" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="880736" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1594">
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
		<layer id="365" name="Constant_101296" type="Const" version="opset1">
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
		<layer id="366" name="Convert_101297" type="Convert" version="opset1">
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
		<layer id="367" name="Constant_101298" type="Const" version="opset1">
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
		<layer id="372" name="Constant_13991" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="373" name="MVN_13992" type="MVN" version="opset6">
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
		<layer id="375" name="Constant_13995" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="376" name="ShapeOf_14001" type="ShapeOf" version="opset3">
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
		<layer id="377" name="ShapeOf_13993" type="ShapeOf" version="opset3">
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
		<layer id="378" name="ShapeOf_13994" type="ShapeOf" version="opset3">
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
		<layer id="379" name="Constant_13996" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="380" name="Subtract_13997" type="Subtract" version="opset1">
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
		<layer id="381" name="Broadcast_13998" type="Broadcast" version="opset3">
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
		<layer id="382" name="Concat_14002" type="Concat" version="opset1">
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
		<layer id="383" name="Reshape_14003" type="Reshape" version="opset1">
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
		<layer id="384" name="Multiply_14004" type="Multiply" version="opset1">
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
		<layer id="386" name="Constant_14005" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="387" name="ShapeOf_14011" type="ShapeOf" version="opset3">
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
		<layer id="388" name="Constant_14006" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="389" name="Subtract_14007" type="Subtract" version="opset1">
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
		<layer id="390" name="Broadcast_14008" type="Broadcast" version="opset3">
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
		<layer id="391" name="Concat_14012" type="Concat" version="opset1">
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
		<layer id="392" name="Reshape_14013" type="Reshape" version="opset1">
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
		<layer id="396" name="onnx::Mul_1595" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="1130340" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1595">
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
		<layer id="398" name="onnx::Add_1596" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="1130724" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1596">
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
		<layer id="405" name="Constant_14027" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="406" name="ShapeOf_14028" type="ShapeOf" version="opset3">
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
		<layer id="407" name="Broadcast_14029" type="Broadcast" version="opset3">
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
		<layer id="413" name="Constant_14037" type="Const" version="opset1">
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
		<layer id="416" name="Constant_101300" type="Const" version="opset1">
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
		<layer id="417" name="Convert_101301" type="Convert" version="opset1">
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
		<layer id="418" name="Constant_101302" type="Const" version="opset1">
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
		<layer id="422" name="Constant_14106" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="423" name="ShapeOf_14112" type="ShapeOf" version="opset3">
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
		<layer id="424" name="ShapeOf_14104" type="ShapeOf" version="opset3">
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
		<layer id="425" name="ShapeOf_14105" type="ShapeOf" version="opset3">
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
		<layer id="426" name="Constant_14107" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="427" name="Subtract_14108" type="Subtract" version="opset1">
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
		<layer id="428" name="Broadcast_14109" type="Broadcast" version="opset3">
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
		<layer id="429" name="Concat_14113" type="Concat" version="opset1">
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
		<layer id="430" name="Reshape_14114" type="Reshape" version="opset1">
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
		<layer id="435" name="Constant_14120" type="Const" version="opset1">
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
		<layer id="446" name="Constant_14130" type="Const" version="opset1">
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
		<layer id="451" name="Constant_14138" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="452" name="Split_14139" type="Split" version="opset1">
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
		<layer id="453" name="Constant_14137" type="Const" version="opset1">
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
		<layer id="455" name="Constant_14146" type="Const" version="opset1">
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
		<layer id="472" name="Constant_101304" type="Const" version="opset1">
			<data element_type="i8" shape="96, 32" offset="1138540" size="3072" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="473" name="Convert_101305" type="Convert" version="opset1">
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
		<layer id="474" name="Constant_101306" type="Const" version="opset1">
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
		<layer id="483" name="Constant_14057" type="Const" version="opset1">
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
		<layer id="497" name="Constant_14081" type="Const" version="opset1">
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
		<layer id="506" name="Constant_14092" type="Const" version="opset1">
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
				<port id="0" precision="FP32" names="model.encoders.1.layers.1.attn.weights.bias">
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
		<layer id="517" name="Constant_101308" type="Const" version="opset1">
			<data element_type="i8" shape="96, 16" offset="1141804" size="1536" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="518" name="Convert_101309" type="Convert" version="opset1">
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
		<layer id="519" name="Constant_101310" type="Const" version="opset1">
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
		<layer id="536" name="Constant_14099" type="Const" version="opset1">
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
		<layer id="544" name="Constant_14156" type="Const" version="opset1">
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
		<layer id="553" name="Constant_101312" type="Const" version="opset1">
			<data element_type="i8" shape="96, 96" offset="1143412" size="9216" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="554" name="Convert_101313" type="Convert" version="opset1">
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
		<layer id="555" name="Constant_101314" type="Const" version="opset1">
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
		<layer id="566" name="Constant_14175" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="567" name="Constant_14174" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="568" name="Constant_14173" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="569" name="Range_14176" type="Range" version="opset4">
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
		<layer id="570" name="MVN_14177" type="MVN" version="opset6">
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
		<layer id="572" name="Multiply_14185" type="Multiply" version="opset1">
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
				<port id="0" precision="FP32">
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
		<layer id="582" name="Constant_101316" type="Const" version="opset1">
			<data element_type="i8" shape="96, 192" offset="1154940" size="18432" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>192</dim>
				</port>
			</output>
		</layer>
		<layer id="583" name="Convert_101317" type="Convert" version="opset1">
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
		<layer id="584" name="Constant_101318" type="Const" version="opset1">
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
		<layer id="594" name="Constant_101320" type="Const" version="opset1">
			<data element_type="i8" shape="192, 96" offset="1174144" size="18432" />
			<output>
				<port id="0" precision="I8">
					<dim>192</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="595" name="Convert_101321" type="Convert" version="opset1">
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
		<layer id="596" name="Constant_101322" type="Const" version="opset1">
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
		<layer id="601" name="Constant_14201" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="602" name="Constant_14200" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="603" name="Constant_14199" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="604" name="Range_14202" type="Range" version="opset4">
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
		<layer id="605" name="MVN_14203" type="MVN" version="opset6">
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
		<layer id="607" name="Multiply_14211" type="Multiply" version="opset1">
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
		<layer id="610" name="Constant_14213" type="Const" version="opset1">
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
		<layer id="619" name="Constant_101324" type="Const" version="opset1">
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
		<layer id="620" name="Convert_101325" type="Convert" version="opset1">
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
		<layer id="621" name="Constant_101326" type="Const" version="opset1">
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
		<layer id="626" name="Constant_14224" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="627" name="MVN_14225" type="MVN" version="opset6">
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
		<layer id="629" name="Constant_14228" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="630" name="ShapeOf_14234" type="ShapeOf" version="opset3">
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
		<layer id="631" name="ShapeOf_14226" type="ShapeOf" version="opset3">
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
		<layer id="632" name="ShapeOf_14227" type="ShapeOf" version="opset3">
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
		<layer id="633" name="Constant_14229" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="634" name="Subtract_14230" type="Subtract" version="opset1">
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
		<layer id="635" name="Broadcast_14231" type="Broadcast" version="opset3">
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
		<layer id="636" name="Concat_14235" type="Concat" version="opset1">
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
		<layer id="637" name="Reshape_14236" type="Reshape" version="opset1">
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
		<layer id="638" name="Multiply_14237" type="Multiply" version="opset1">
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
		<layer id="640" name="Constant_14238" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="641" name="ShapeOf_14244" type="ShapeOf" version="opset3">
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
		<layer id="642" name="Constant_14239" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="643" name="Subtract_14240" type="Subtract" version="opset1">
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
		<layer id="644" name="Broadcast_14241" type="Broadcast" version="opset3">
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
		<layer id="645" name="Concat_14245" type="Concat" version="opset1">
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
		<layer id="646" name="Reshape_14246" type="Reshape" version="opset1">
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
		<layer id="650" name="onnx::Mul_1668" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="1442952" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1668">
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
		<layer id="652" name="onnx::Add_1669" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="1443336" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1669">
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
		<layer id="660" name="Constant_101328" type="Const" version="opset1">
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
		<layer id="661" name="Convert_101329" type="Convert" version="opset1">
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
		<layer id="662" name="Constant_101330" type="Const" version="opset1">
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
		<layer id="667" name="Constant_14262" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="668" name="MVN_14263" type="MVN" version="opset6">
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
		<layer id="670" name="Constant_14266" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="671" name="ShapeOf_14272" type="ShapeOf" version="opset3">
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
		<layer id="672" name="ShapeOf_14264" type="ShapeOf" version="opset3">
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
		<layer id="673" name="ShapeOf_14265" type="ShapeOf" version="opset3">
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
		<layer id="674" name="Constant_14267" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="675" name="Subtract_14268" type="Subtract" version="opset1">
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
		<layer id="676" name="Broadcast_14269" type="Broadcast" version="opset3">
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
		<layer id="677" name="Concat_14273" type="Concat" version="opset1">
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
		<layer id="678" name="Reshape_14274" type="Reshape" version="opset1">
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
		<layer id="679" name="Multiply_14275" type="Multiply" version="opset1">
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
		<layer id="681" name="Constant_14276" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="682" name="ShapeOf_14282" type="ShapeOf" version="opset3">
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
		<layer id="683" name="Constant_14277" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="684" name="Subtract_14278" type="Subtract" version="opset1">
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
		<layer id="685" name="Broadcast_14279" type="Broadcast" version="opset3">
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
		<layer id="686" name="Concat_14283" type="Concat" version="opset1">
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
		<layer id="687" name="Reshape_14284" type="Reshape" version="opset1">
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
		<layer id="691" name="onnx::Mul_1670" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="1692940" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1670">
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
		<layer id="693" name="onnx::Add_1671" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1, 1, 1" offset="1693324" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1671">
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
		<layer id="700" name="Constant_14298" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="701" name="ShapeOf_14299" type="ShapeOf" version="opset3">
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
		<layer id="702" name="Broadcast_14300" type="Broadcast" version="opset3">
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
		<layer id="710" name="/encoders.1/Reshape/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1693752" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="711" name="/encoders.1/Reshape/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1693756" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="712" name="/encoders.1/Reshape/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1693752" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="713" name="/encoders.1/Reshape/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1693756" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="714" name="/encoders.1/Reshape/fq_output_0" type="FakeQuantize" version="opset1">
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
		<layer id="715" name="Constant_101332" type="Const" version="opset1">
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
		<layer id="716" name="Convert_101333" type="Convert" version="opset1">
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
		<layer id="717" name="Constant_101334" type="Const" version="opset1">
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
		<layer id="722" name="Constant_14317" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="723" name="MVN_14318" type="MVN" version="opset6">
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
		<layer id="725" name="Constant_14321" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="726" name="ShapeOf_14327" type="ShapeOf" version="opset3">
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
		<layer id="727" name="ShapeOf_14319" type="ShapeOf" version="opset3">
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
		<layer id="728" name="ShapeOf_14320" type="ShapeOf" version="opset3">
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
		<layer id="729" name="Constant_14322" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="730" name="Subtract_14323" type="Subtract" version="opset1">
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
		<layer id="731" name="Broadcast_14324" type="Broadcast" version="opset3">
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
		<layer id="732" name="Concat_14328" type="Concat" version="opset1">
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
		<layer id="733" name="Reshape_14329" type="Reshape" version="opset1">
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
		<layer id="734" name="Multiply_14330" type="Multiply" version="opset1">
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
		<layer id="736" name="Constant_14331" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="737" name="ShapeOf_14337" type="ShapeOf" version="opset3">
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
		<layer id="738" name="Constant_14332" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="739" name="Subtract_14333" type="Subtract" version="opset1">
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
		<layer id="740" name="Broadcast_14334" type="Broadcast" version="opset3">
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
		<layer id="741" name="Concat_14338" type="Concat" version="opset1">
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
		<layer id="742" name="Reshape_14339" type="Reshape" version="opset1">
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
		<layer id="746" name="onnx::Mul_1678" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="1818368" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1678">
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
		<layer id="748" name="onnx::Add_1679" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="1818560" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1679">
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
		<layer id="751" name="/head/convs.1/convs.1.2/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="752" name="/head/convs.1/convs.1.2/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1818752" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="753" name="/head/convs.1/convs.1.2/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="754" name="/head/convs.1/convs.1.2/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1818752" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="755" name="/head/convs.1/convs.1.2/Relu/fq_output_0" type="FakeQuantize" version="opset1">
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
		<layer id="756" name="Constant_101336" type="Const" version="opset1">
			<data element_type="i8" shape="48, 48, 2, 2, 2" offset="1818756" size="18432" />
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
		<layer id="757" name="Convert_101337" type="Convert" version="opset1">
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
		<layer id="758" name="Constant_101338" type="Const" version="opset1">
			<data element_type="f32" shape="1, 48, 1, 1, 1" offset="1837188" size="192" />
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
		<layer id="759" name="/head/ups.0/ups.0.0/ConvTranspose/fq_weights_1" type="Multiply" version="opset1">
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
		<layer id="760" name="/head/ups.0/ups.0.0/ConvTranspose" type="ConvolutionBackpropData" version="opset1">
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
		<layer id="761" name="/head/ups.0/ups.0.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/head/ups.0/ups.0.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="762" name="/head/ups.0/ups.0.1/Reshape" type="Reshape" version="opset1">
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
		<layer id="763" name="Constant_14354" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="764" name="MVN_14355" type="MVN" version="opset6">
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
		<layer id="765" name="/head/ups.0/ups.0.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/ups.0/ups.0.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="766" name="Constant_14358" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="767" name="ShapeOf_14364" type="ShapeOf" version="opset3">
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
		<layer id="768" name="ShapeOf_14356" type="ShapeOf" version="opset3">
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
		<layer id="769" name="ShapeOf_14357" type="ShapeOf" version="opset3">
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
		<layer id="770" name="Constant_14359" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="771" name="Subtract_14360" type="Subtract" version="opset1">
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
		<layer id="772" name="Broadcast_14361" type="Broadcast" version="opset3">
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
		<layer id="773" name="Concat_14365" type="Concat" version="opset1">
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
		<layer id="774" name="Reshape_14366" type="Reshape" version="opset1">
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
		<layer id="775" name="Multiply_14367" type="Multiply" version="opset1">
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
		<layer id="776" name="/head/ups.0/ups.0.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/ups.0/ups.0.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="777" name="Constant_14368" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="778" name="ShapeOf_14374" type="ShapeOf" version="opset3">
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
		<layer id="779" name="Constant_14369" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="780" name="Subtract_14370" type="Subtract" version="opset1">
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
		<layer id="781" name="Broadcast_14371" type="Broadcast" version="opset3">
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
		<layer id="782" name="Concat_14375" type="Concat" version="opset1">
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
		<layer id="783" name="Reshape_14376" type="Reshape" version="opset1">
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
		<layer id="784" name="/head/ups.0/ups.0.1/InstanceNormalization" type="Add" version="opset1">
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
		<layer id="785" name="/head/ups.0/ups.0.1/Shape" type="ShapeOf" version="opset3">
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
		<layer id="786" name="/head/ups.0/ups.0.1/Reshape_1" type="Reshape" version="opset1">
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
		<layer id="787" name="onnx::Mul_1680" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="1837380" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1680">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="788" name="/head/ups.0/ups.0.1/Mul" type="Multiply" version="opset1">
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
		<layer id="789" name="onnx::Add_1681" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="1837572" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1681">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="790" name="/head/ups.0/ups.0.1/Add" type="Add" version="opset1">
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
		<layer id="791" name="/head/ups.0/ups.0.2/Relu" type="ReLU" version="opset1">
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
		<layer id="792" name="model.encoders.0.query" type="Const" version="opset1">
			<data element_type="f32" shape="10000, 48" offset="1837764" size="1920000" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.query">
					<dim>10000</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="793" name="/encoders.0/pos/pos.0/Constant" type="Const" version="opset1">
			<data element_type="f32" shape="10000, 3" offset="3757764" size="120000" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/pos/pos.0/Constant_output_0">
					<dim>10000</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="794" name="model.encoders.0.pos.0.weight" type="Const" version="opset1">
			<data element_type="f32" shape="48, 3" offset="3877764" size="576" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.pos.0.weight">
					<dim>48</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="795" name="/encoders.0/pos/pos.0/Gemm/WithoutBiases" type="MatMul" version="opset1">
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
		<layer id="796" name="Constant_13250" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="797" name="Multiply_13253" type="Multiply" version="opset1">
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
		<layer id="798" name="Constant_13251" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="799" name="model.encoders.0.pos.0.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="3878340" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.pos.0.bias">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="800" name="Multiply_13254" type="Multiply" version="opset1">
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
		<layer id="801" name="/encoders.0/pos/pos.0/Gemm" type="Add" version="opset1">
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
		<layer id="802" name="/encoders.0/pos/pos.1/Relu" type="ReLU" version="opset1">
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
		<layer id="803" name="model.encoders.0.pos.2.weight" type="Const" version="opset1">
			<data element_type="f32" shape="48, 48" offset="3878532" size="9216" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.pos.2.weight">
					<dim>48</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="804" name="/encoders.0/pos/pos.2/Gemm/WithoutBiases" type="MatMul" version="opset1">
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
		<layer id="805" name="Constant_13259" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="806" name="Multiply_13262" type="Multiply" version="opset1">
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
		<layer id="807" name="Constant_13260" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="808" name="model.encoders.0.pos.2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="3887748" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.pos.2.bias">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="809" name="Multiply_13263" type="Multiply" version="opset1">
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
		<layer id="810" name="/encoders.0/pos/pos.2/Gemm" type="Add" version="opset1">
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
		<layer id="811" name="/encoders.0/Add" type="Add" version="opset1">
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
		<layer id="812" name="/encoders.0/Constant_16" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_16_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="813" name="/encoders.0/Unsqueeze_2" type="Unsqueeze" version="opset1">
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
		<layer id="814" name="/encoders.0/Constant_17" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="533800" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_17_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="815" name="Constant_13272" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="816" name="/encoders.0/Constant_18" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_18_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="817" name="/encoders.0/ConstantOfShape" type="Broadcast" version="opset3">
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
		<layer id="818" name="/encoders.0/Constant_19" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_19_output_0" />
			</output>
		</layer>
		<layer id="819" name="/encoders.0/Mul" type="Multiply" version="opset1">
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
		<layer id="820" name="/encoders.0/Equal" type="Equal" version="opset1">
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
		<layer id="821" name="/encoders.0/Where" type="Select" version="opset1">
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
		<layer id="822" name="/encoders.0/Expand" type="Broadcast" version="opset3">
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
		<layer id="823" name="model.encoders.0.layers.0.attn.out_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="3887940" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.attn.out_proj.bias">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="824" name="/encoders.0/layers.0/attn/Shape" type="ShapeOf" version="opset3">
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
		<layer id="825" name="/encoders.0/layers.0/attn/Constant_30" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_30_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="826" name="/encoders.0/layers.0/attn/Constant_31" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_31_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="827" name="Constant_13392" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="828" name="ShapeOf_13393" type="ShapeOf" version="opset3">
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
		<layer id="829" name="Broadcast_13394" type="Broadcast" version="opset3">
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
		<layer id="830" name="/encoders.0/layers.0/attn/Constant_29" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_29_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="831" name="/encoders.0/layers.0/attn/Slice" type="Slice" version="opset8">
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
		<layer id="832" name="/encoders.0/layers.0/attn/Constant_35" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_35_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="833" name="/encoders.0/layers.0/attn/Constant_33" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_33_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="834" name="/encoders.0/layers.0/attn/Constant_34" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534240" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_34_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="835" name="Constant_13402" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="836" name="ShapeOf_13403" type="ShapeOf" version="opset3">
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
		<layer id="837" name="Broadcast_13404" type="Broadcast" version="opset3">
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
		<layer id="838" name="/encoders.0/layers.0/attn/Constant_32" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_32_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="839" name="/encoders.0/layers.0/attn/Slice_1" type="Slice" version="opset8">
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
		<layer id="840" name="/encoders.0/layers.0/attn/Concat_1" type="Concat" version="opset1">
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
		<layer id="841" name="/encoders.0/layers.0/attn/Reshape_6" type="Reshape" version="opset1">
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
		<layer id="842" name="/encoders.0/layers.0/attn/Reshape_6/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="3888132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="843" name="/encoders.0/layers.0/attn/Reshape_6/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="3888136" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="844" name="/encoders.0/layers.0/attn/Reshape_6/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="3888132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="845" name="/encoders.0/layers.0/attn/Reshape_6/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="3888136" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="846" name="/encoders.0/layers.0/attn/Reshape_6/fq_output_0" type="FakeQuantize" version="opset1">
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
		<layer id="847" name="Constant_101340" type="Const" version="opset1">
			<data element_type="i8" shape="48, 64, 1, 1" offset="3888140" size="3072" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="848" name="Convert_101341" type="Convert" version="opset1">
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
		<layer id="849" name="Constant_101342" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="3891212" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="850" name="/encoders.0/layers.0/attn/value_proj/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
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
		<layer id="851" name="/encoders.0/layers.0/attn/value_proj/Conv/WithoutBiases" type="Convolution" version="opset1">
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
		<layer id="852" name="model.encoders.0.layers.0.attn.value_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="3891404" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.attn.value_proj.bias">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="853" name="Constant_13417" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="854" name="ShapeOf_13423" type="ShapeOf" version="opset3">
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
		<layer id="855" name="ShapeOf_13415" type="ShapeOf" version="opset3">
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
		<layer id="856" name="ShapeOf_13416" type="ShapeOf" version="opset3">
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
		<layer id="857" name="Constant_13418" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="858" name="Subtract_13419" type="Subtract" version="opset1">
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
		<layer id="859" name="Broadcast_13420" type="Broadcast" version="opset3">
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
		<layer id="860" name="Concat_13424" type="Concat" version="opset1">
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
		<layer id="861" name="Reshape_13425" type="Reshape" version="opset1">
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
		<layer id="862" name="/encoders.0/layers.0/attn/value_proj/Conv" type="Add" version="opset1">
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
		<layer id="863" name="/encoders.0/layers.0/attn/Constant_36" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="3891600" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_36_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="864" name="/encoders.0/layers.0/attn/Reshape_7" type="Reshape" version="opset1">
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
		<layer id="865" name="/encoders.0/layers.0/attn/Constant_38" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="541216" size="16" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_38_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="866" name="Constant_13432" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="867" name="/encoders.0/layers.0/attn/Constant_37" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="541232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_37_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="868" name="/encoders.0/layers.0/attn/ConstantOfShape_1" type="Broadcast" version="opset3">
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
		<layer id="869" name="/encoders.0/layers.0/attn/Concat_2" type="Concat" version="opset1">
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
		<layer id="870" name="/encoders.0/layers.0/attn/Constant_39" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="541240" size="16" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_39_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="871" name="/encoders.0/layers.0/attn/Reshape_8" type="Reshape" version="opset1">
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
		<layer id="872" name="/encoders.0/layers.0/attn/Constant_41" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_41_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="873" name="/encoders.0/layers.0/attn/Constant_42" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="541256" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_42_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="874" name="/encoders.0/layers.0/attn/Constant_43" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_43_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="875" name="/encoders.0/layers.0/attn/Constant_40" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_40_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="876" name="/encoders.0/layers.0/attn/Slice_2" type="Slice" version="opset8">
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
		<layer id="877" name="Constant_13442" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="541264" size="16" />
			<output>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="878" name="/encoders.0/layers.0/attn/Transpose_2" type="Transpose" version="opset1">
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
		<layer id="879" name="/encoders.0/layers.0/attn/Constant_44" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_44_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="880" name="/encoders.0/layers.0/attn/Reshape_9" type="Reshape" version="opset1">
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
		<layer id="881" name="/encoders.0/layers.0/attn/Cast_4" type="Convert" version="opset1">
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
		<layer id="882" name="Constant_13450" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="883" name="Split_13451" type="Split" version="opset1">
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
		<layer id="884" name="Constant_13449" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="885" name="/encoders.0/layers.0/attn/Pad" type="Pad" version="opset12">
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
		<layer id="886" name="Constant_13458" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="541288" size="48" />
			<output>
				<port id="0" precision="I64">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="887" name="/encoders.0/layers.0/attn/Transpose_3" type="Transpose" version="opset1">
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
		<layer id="888" name="/encoders.0/layers.0/attn/Constant_45" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="3891648" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_45_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="889" name="/encoders.0/layers.0/attn/Reshape_10" type="Reshape" version="opset1">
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
		<layer id="890" name="Constant_230" type="Const" version="opset1">
			<data element_type="f32" shape="10000, 4" offset="3891680" size="160000" />
			<output>
				<port id="0" precision="FP32" names="onnx::Einsum_155">
					<dim>10000</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="891" name="/encoders.0/Einsum" type="Einsum" version="opset7">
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
		<layer id="892" name="Constant_13208" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="893" name="/encoders.0/Gather" type="Gather" version="opset8">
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
		<layer id="894" name="/encoders.0/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="561368" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_2_output_0" />
			</output>
		</layer>
		<layer id="895" name="/encoders.0/Greater" type="Greater" version="opset1">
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
		<layer id="896" name="/encoders.0/Constant_5" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_5_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="897" name="/encoders.0/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_6_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="898" name="/encoders.0/Constant_7" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_7_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="899" name="/encoders.0/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="900" name="/encoders.0/Slice" type="Slice" version="opset8">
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
		<layer id="901" name="Constant_13220" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="561372" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="902" name="/encoders.0/Constant_8" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="561368" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_8_output_0" />
			</output>
		</layer>
		<layer id="903" name="Maximum_13221" type="Maximum" version="opset1">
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
		<layer id="904" name="/encoders.0/Clip" type="Minimum" version="opset1">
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
		<layer id="905" name="/encoders.0/Constant_9" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_9_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="906" name="/encoders.0/Unsqueeze" type="Unsqueeze" version="opset1">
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
		<layer id="907" name="/encoders.0/Div" type="Divide" version="opset1">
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
		<layer id="908" name="/encoders.0/Constant_10" type="Const" version="opset1">
			<data element_type="f32" shape="2" offset="561376" size="8" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_10_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="909" name="/encoders.0/Div_1" type="Divide" version="opset1">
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
		<layer id="910" name="Constant_13228" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="911" name="/encoders.0/Gather_1" type="Gather" version="opset8">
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
		<layer id="912" name="/encoders.0/Constant_11" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_11_output_0" />
			</output>
		</layer>
		<layer id="913" name="/encoders.0/GreaterOrEqual" type="GreaterEqual" version="opset1">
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
				<port id="2" precision="BOOL" names="/encoders.0/GreaterOrEqual_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="914" name="/encoders.0/Constant_12" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_12_output_0" />
			</output>
		</layer>
		<layer id="915" name="/encoders.0/LessOrEqual" type="LessEqual" version="opset1">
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
				<port id="2" precision="BOOL" names="/encoders.0/LessOrEqual_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="916" name="/encoders.0/And" type="LogicalAnd" version="opset1">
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
		<layer id="917" name="Constant_13235" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533832" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="918" name="/encoders.0/Gather_2" type="Gather" version="opset8">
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
		<layer id="919" name="/encoders.0/Constant_13" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_13_output_0" />
			</output>
		</layer>
		<layer id="920" name="/encoders.0/GreaterOrEqual_1" type="GreaterEqual" version="opset1">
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
				<port id="2" precision="BOOL" names="/encoders.0/GreaterOrEqual_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="921" name="/encoders.0/And_1" type="LogicalAnd" version="opset1">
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
		<layer id="922" name="/encoders.0/Constant_14" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/Constant_14_output_0" />
			</output>
		</layer>
		<layer id="923" name="/encoders.0/LessOrEqual_1" type="LessEqual" version="opset1">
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
				<port id="2" precision="BOOL" names="/encoders.0/LessOrEqual_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>10000</dim>
				</port>
			</output>
		</layer>
		<layer id="924" name="/encoders.0/And_2" type="LogicalAnd" version="opset1">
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
		<layer id="925" name="/encoders.0/And_3" type="LogicalAnd" version="opset1">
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
		<layer id="926" name="/encoders.0/And_4" type="LogicalAnd" version="opset1">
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
		<layer id="927" name="/encoders.0/layers.0/attn/Cast" type="Convert" version="opset1">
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
		<layer id="928" name="/encoders.0/layers.0/attn/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="561384" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_output_0" />
			</output>
		</layer>
		<layer id="929" name="/encoders.0/layers.0/attn/Mul" type="Multiply" version="opset1">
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
		<layer id="930" name="/encoders.0/layers.0/attn/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="1, 6, 1" offset="561392" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_1_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="931" name="/encoders.0/layers.0/attn/Sub" type="Subtract" version="opset1">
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
		<layer id="932" name="Constant_13290" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="933" name="/encoders.0/layers.0/attn/TopK" type="TopK" version="opset11">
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
		<layer id="934" name="/encoders.0/layers.0/attn/Constant_17" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="4051680" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_17_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="935" name="/encoders.0/layers.0/attn/Reshape_3" type="Reshape" version="opset1">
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
		<layer id="936" name="/encoders.0/layers.0/attn/Constant_19" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="4051720" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_19_output_0" />
			</output>
		</layer>
		<layer id="937" name="/encoders.0/layers.0/attn/Mul_3" type="Multiply" version="opset1">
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
		<layer id="938" name="/encoders.0/layers.0/attn/Cast_3" type="Convert" version="opset1">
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
		<layer id="939" name="/encoders.0/layers.0/attn/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="940" name="/encoders.0/layers.0/attn/Unsqueeze" type="Unsqueeze" version="opset1">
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
		<layer id="941" name="/encoders.0/layers.0/attn/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="561488" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_6_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="942" name="Constant_13298" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="943" name="/encoders.0/layers.0/attn/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="561520" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="944" name="/encoders.0/layers.0/attn/ConstantOfShape" type="Broadcast" version="opset3">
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
		<layer id="945" name="/encoders.0/layers.0/attn/Constant_5" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_5_output_0" />
			</output>
		</layer>
		<layer id="946" name="/encoders.0/layers.0/attn/Mul_1" type="Multiply" version="opset1">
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
		<layer id="947" name="/encoders.0/layers.0/attn/Equal" type="Equal" version="opset1">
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
		<layer id="948" name="/encoders.0/layers.0/attn/Constant_7" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="561488" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_7_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="949" name="/encoders.0/layers.0/attn/Where" type="Select" version="opset1">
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
		<layer id="950" name="/encoders.0/layers.0/attn/Expand" type="Broadcast" version="opset3">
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
		<layer id="951" name="/encoders.0/layers.0/attn/GatherElements_1" type="GatherElements" version="opset6">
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
		<layer id="952" name="/encoders.0/layers.0/attn/Constant_11" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="4051728" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_11_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="953" name="/encoders.0/layers.0/attn/Reshape_2" type="Reshape" version="opset1">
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
		<layer id="954" name="model.encoders.0.layers.0.attn.offsets.bias" type="Const" version="opset1">
			<data element_type="f32" shape="32" offset="4051776" size="128" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.attn.offsets.bias">
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="955" name="onnx::MatMul_1382" type="Const" version="opset1">
			<data element_type="f32" shape="48, 32" offset="4051904" size="6144" />
			<output>
				<port id="0" precision="FP32" names="onnx::MatMul_1382">
					<dim>48</dim>
					<dim>32</dim>
				</port>
			</output>
		</layer>
		<layer id="956" name="/encoders.0/layers.0/attn/offsets/MatMul" type="MatMul" version="opset1">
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
		<layer id="957" name="/encoders.0/layers.0/attn/offsets/Add" type="Add" version="opset1">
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
		<layer id="958" name="/encoders.0/layers.0/attn/Constant_9" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="4058048" size="48" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_9_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="959" name="/encoders.0/layers.0/attn/Reshape" type="Reshape" version="opset1">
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
		<layer id="960" name="/encoders.0/layers.0/attn/Constant_12" type="Const" version="opset1">
			<data element_type="f32" shape="2" offset="4058096" size="8" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_12_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="961" name="/encoders.0/layers.0/attn/Div_1" type="Divide" version="opset1">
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
		<layer id="962" name="/encoders.0/layers.0/attn/Add" type="Add" version="opset1">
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
		<layer id="963" name="Constant_13339" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="534240" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="964" name="/encoders.0/layers.0/attn/Gather" type="Gather" version="opset8">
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
		<layer id="965" name="/encoders.0/layers.0/attn/Constant_13" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4058104" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_13_output_0" />
			</output>
		</layer>
		<layer id="966" name="/encoders.0/layers.0/attn/Mul_2" type="Multiply" version="opset1">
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
		<layer id="967" name="/encoders.0/layers.0/attn/Constant_14" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574052" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_14_output_0" />
			</output>
		</layer>
		<layer id="968" name="/encoders.0/layers.0/attn/Sub_1" type="Subtract" version="opset1">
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
		<layer id="969" name="/encoders.0/layers.0/attn/Add_1" type="Add" version="opset1">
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
		<layer id="970" name="/encoders.0/layers.0/attn/Constant_20" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574052" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_20_output_0" />
			</output>
		</layer>
		<layer id="971" name="/encoders.0/layers.0/attn/Add_2" type="Add" version="opset1">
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
		<layer id="972" name="Constant_13361" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="973" name="/encoders.0/layers.0/attn/Constant_21" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4058108" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_21_output_0" />
			</output>
		</layer>
		<layer id="974" name="/encoders.0/layers.0/attn/Reciprocal" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="true" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Reciprocal_output_0" />
			</output>
		</layer>
		<layer id="975" name="/encoders.0/layers.0/attn/Constant_22" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574060" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_22_output_0" />
			</output>
		</layer>
		<layer id="976" name="/encoders.0/layers.0/attn/Mul_4" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32" />
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/encoders.0/layers.0/attn/Mul_4_output_0" />
			</output>
		</layer>
		<layer id="977" name="/encoders.0/layers.0/attn/Mul_5" type="Multiply" version="opset1">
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
		<layer id="978" name="/encoders.0/layers.0/attn/Constant_23" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_23_output_0" />
			</output>
		</layer>
		<layer id="979" name="/encoders.0/layers.0/attn/Sub_2" type="Subtract" version="opset1">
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
		<layer id="980" name="/encoders.0/layers.0/attn/Constant_26" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_26_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="981" name="/encoders.0/layers.0/attn/Unsqueeze_1" type="Unsqueeze" version="opset1">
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
		<layer id="982" name="Constant_13368" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="534240" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="983" name="/encoders.0/layers.0/attn/Gather_1" type="Gather" version="opset8">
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
		<layer id="984" name="/encoders.0/layers.0/attn/Constant_24" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="574060" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_24_output_0" />
			</output>
		</layer>
		<layer id="985" name="/encoders.0/layers.0/attn/Mul_6" type="Multiply" version="opset1">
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
		<layer id="986" name="/encoders.0/layers.0/attn/Constant_25" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_25_output_0" />
			</output>
		</layer>
		<layer id="987" name="/encoders.0/layers.0/attn/Sub_3" type="Subtract" version="opset1">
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
		<layer id="988" name="/encoders.0/layers.0/attn/Constant_27" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_27_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="989" name="/encoders.0/layers.0/attn/Unsqueeze_2" type="Unsqueeze" version="opset1">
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
		<layer id="990" name="/encoders.0/layers.0/attn/Concat" type="Concat" version="opset1">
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
		<layer id="991" name="Constant_13379" type="Const" version="opset1">
			<data element_type="i64" shape="6" offset="574064" size="48" />
			<output>
				<port id="0" precision="I64">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="992" name="/encoders.0/layers.0/attn/Transpose" type="Transpose" version="opset1">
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
		<layer id="993" name="/encoders.0/layers.0/attn/Constant_28" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="4058112" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_28_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="994" name="/encoders.0/layers.0/attn/Reshape_4" type="Reshape" version="opset1">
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
		<layer id="995" name="/encoders.0/layers.0/attn/GridSample" type="GridSample" version="opset9">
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
		<layer id="996" name="model.encoders.0.layers.0.attn.weights.bias" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="4058144" size="64" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.attn.weights.bias">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="997" name="onnx::MatMul_1390" type="Const" version="opset1">
			<data element_type="f32" shape="48, 16" offset="4058208" size="3072" />
			<output>
				<port id="0" precision="FP32" names="onnx::MatMul_1390">
					<dim>48</dim>
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="998" name="/encoders.0/layers.0/attn/weights/MatMul" type="MatMul" version="opset1">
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
		<layer id="999" name="/encoders.0/layers.0/attn/weights/Add" type="Add" version="opset1">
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
		<layer id="1000" name="/encoders.0/layers.0/attn/Constant_10" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="4061280" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_10_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1001" name="/encoders.0/layers.0/attn/Reshape_1" type="Reshape" version="opset1">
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
		<layer id="1002" name="/encoders.0/layers.0/attn/Softmax" type="SoftMax" version="opset8">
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
		<layer id="1003" name="/encoders.0/layers.0/attn/GatherElements" type="GatherElements" version="opset6">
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
		<layer id="1004" name="/encoders.0/layers.0/attn/Cast_1" type="Convert" version="opset1">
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
		<layer id="1005" name="Constant_13317" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="561372" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1006" name="/encoders.0/layers.0/attn/Constant_8" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="496152" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_8_output_0" />
			</output>
		</layer>
		<layer id="1007" name="/encoders.0/layers.0/attn/ReduceSum" type="ReduceSum" version="opset1">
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
		<layer id="1008" name="Maximum_13318" type="Maximum" version="opset1">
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
		<layer id="1009" name="/encoders.0/layers.0/attn/Clip" type="Minimum" version="opset1">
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
		<layer id="1010" name="/encoders.0/layers.0/attn/Div" type="Divide" version="opset1">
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
		<layer id="1011" name="/encoders.0/layers.0/attn/Constant_18" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="4051680" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_18_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1012" name="/encoders.0/layers.0/attn/Reshape_5" type="Reshape" version="opset1">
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
		<layer id="1013" name="/encoders.0/layers.0/attn/Mul_7" type="Multiply" version="opset1">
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
		<layer id="1014" name="/encoders.0/layers.0/attn/Constant_15" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="580392" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_15_output_0" />
			</output>
		</layer>
		<layer id="1015" name="/encoders.0/layers.0/attn/Greater" type="Greater" version="opset1">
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
		<layer id="1016" name="/encoders.0/layers.0/attn/Constant_16" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4058104" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_16_output_0" />
			</output>
		</layer>
		<layer id="1017" name="/encoders.0/layers.0/attn/Less" type="Less" version="opset1">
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
		<layer id="1018" name="/encoders.0/layers.0/attn/And" type="LogicalAnd" version="opset1">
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
		<layer id="1019" name="/encoders.0/layers.0/attn/Cast_2" type="Convert" version="opset1">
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
		<layer id="1020" name="/encoders.0/layers.0/attn/Mul_8" type="Multiply" version="opset1">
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
		<layer id="1021" name="Constant_13386" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="580400" size="40" />
			<output>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1022" name="/encoders.0/layers.0/attn/Transpose_1" type="Transpose" version="opset1">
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
		<layer id="1023" name="/encoders.0/layers.0/attn/Constant_46" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="4061320" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_46_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1024" name="/encoders.0/layers.0/attn/Reshape_11" type="Reshape" version="opset1">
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
		<layer id="1025" name="/encoders.0/layers.0/attn/Mul_9" type="Multiply" version="opset1">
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
		<layer id="1026" name="/encoders.0/layers.0/attn/ReduceSum_1" type="ReduceSum" version="opset1">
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
		<layer id="1027" name="/encoders.0/layers.0/attn/Constant_47" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="4061352" size="32" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_47_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1028" name="/encoders.0/layers.0/attn/Reshape_12" type="Reshape" version="opset1">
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
		<layer id="1029" name="Constant_13470" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="580504" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1030" name="/encoders.0/layers.0/attn/Transpose_4" type="Transpose" version="opset1">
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
		<layer id="1031" name="/encoders.0/layers.0/attn/Constant_48" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="4061384" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_48_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1032" name="/encoders.0/layers.0/attn/Reshape_13" type="Reshape" version="opset1">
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
		<layer id="1033" name="/encoders.0/layers.0/attn/Reshape_13/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4061408" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1034" name="/encoders.0/layers.0/attn/Reshape_13/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4061412" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1035" name="/encoders.0/layers.0/attn/Reshape_13/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4061408" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1036" name="/encoders.0/layers.0/attn/Reshape_13/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4061412" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1037" name="/encoders.0/layers.0/attn/Reshape_13/fq_output_0" type="FakeQuantize" version="opset1">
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
		<layer id="1038" name="Constant_101344" type="Const" version="opset1">
			<data element_type="i8" shape="48, 48" offset="4061416" size="2304" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1039" name="Convert_101345" type="Convert" version="opset1">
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
		<layer id="1040" name="Constant_101346" type="Const" version="opset1">
			<data element_type="f32" shape="1, 48" offset="4063720" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1041" name="/encoders.0/layers.0/attn/out_proj/MatMul/fq_weights_1" type="Multiply" version="opset1">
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
		<layer id="1042" name="/encoders.0/layers.0/attn/out_proj/MatMul" type="MatMul" version="opset1">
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
		<layer id="1043" name="/encoders.0/layers.0/attn/out_proj/Add" type="Add" version="opset1">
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
		<layer id="1044" name="/encoders.0/layers.0/attn/Constant_49" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="4063912" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/attn/Constant_49_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1045" name="/encoders.0/layers.0/attn/Reshape_14" type="Reshape" version="opset1">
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
		<layer id="1046" name="/encoders.0/layers.0/attn/Constant_50" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/attn/Constant_50_output_0" />
			</output>
		</layer>
		<layer id="1047" name="/encoders.0/layers.0/attn/Greater_1" type="Greater" version="opset1">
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
		<layer id="1048" name="/encoders.0/layers.0/attn/Cast_5" type="Convert" version="opset1">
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
		<layer id="1049" name="/encoders.0/layers.0/attn/Mul_10" type="Multiply" version="opset1">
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
		<layer id="1050" name="/encoders.0/layers.0/Add" type="Add" version="opset1">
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
		<layer id="1051" name="Constant_13489" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1052" name="Constant_13488" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1053" name="Constant_13487" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1054" name="Range_13490" type="Range" version="opset4">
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
		<layer id="1055" name="MVN_13491" type="MVN" version="opset6">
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
		<layer id="1056" name="model.encoders.0.layers.0.norm1.weight" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="4063936" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.norm1.weight">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1057" name="Multiply_13499" type="Multiply" version="opset1">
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
		<layer id="1058" name="model.encoders.0.layers.0.norm1.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="4064128" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.norm1.bias">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1059" name="/encoders.0/layers.0/norm1/LayerNormalization" type="Add" version="opset1">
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
		<layer id="1060" name="model.encoders.0.layers.0.ffn.2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="4064320" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1061" name="model.encoders.0.layers.0.ffn.0.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="4064512" size="384" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.ffn.0.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1062" name="/encoders.0/layers.0/ffn/ffn.0/MatMul/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4064896" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1063" name="/encoders.0/layers.0/ffn/ffn.0/MatMul/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4064900" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1064" name="/encoders.0/layers.0/ffn/ffn.0/MatMul/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4064896" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1065" name="/encoders.0/layers.0/ffn/ffn.0/MatMul/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4064900" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1066" name="/encoders.0/layers.0/ffn/ffn.0/MatMul/fq_input_0" type="FakeQuantize" version="opset1">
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
		<layer id="1067" name="Constant_101348" type="Const" version="opset1">
			<data element_type="i8" shape="48, 96" offset="4064904" size="4608" />
			<output>
				<port id="0" precision="I8">
					<dim>48</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1068" name="Convert_101349" type="Convert" version="opset1">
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
		<layer id="1069" name="Constant_101350" type="Const" version="opset1">
			<data element_type="f32" shape="1, 96" offset="4069512" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1070" name="/encoders.0/layers.0/ffn/ffn.0/MatMul/fq_weights_1" type="Multiply" version="opset1">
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
		<layer id="1071" name="/encoders.0/layers.0/ffn/ffn.0/MatMul" type="MatMul" version="opset1">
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
		<layer id="1072" name="/encoders.0/layers.0/ffn/ffn.0/Add" type="Add" version="opset1">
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
		<layer id="1073" name="/encoders.0/layers.0/ffn/ffn.1/Relu" type="ReLU" version="opset1">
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
		<layer id="1074" name="/encoders.0/layers.0/ffn/ffn.1/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1075" name="/encoders.0/layers.0/ffn/ffn.1/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4069896" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1076" name="/encoders.0/layers.0/ffn/ffn.1/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1077" name="/encoders.0/layers.0/ffn/ffn.1/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4069896" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1078" name="/encoders.0/layers.0/ffn/ffn.1/Relu/fq_output_0" type="FakeQuantize" version="opset1">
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
		<layer id="1079" name="Constant_101352" type="Const" version="opset1">
			<data element_type="i8" shape="96, 48" offset="4069900" size="4608" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1080" name="Convert_101353" type="Convert" version="opset1">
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
		<layer id="1081" name="Constant_101354" type="Const" version="opset1">
			<data element_type="f32" shape="1, 48" offset="4074508" size="192" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1082" name="/encoders.0/layers.0/ffn/ffn.2/MatMul/fq_weights_1" type="Multiply" version="opset1">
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
		<layer id="1083" name="/encoders.0/layers.0/ffn/ffn.2/MatMul" type="MatMul" version="opset1">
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
		<layer id="1084" name="/encoders.0/layers.0/ffn/ffn.2/Add" type="Add" version="opset1">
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
		<layer id="1085" name="/encoders.0/layers.0/Add_1" type="Add" version="opset1">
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
		<layer id="1086" name="Constant_13515" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1087" name="Constant_13514" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1088" name="Constant_13513" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1089" name="Range_13516" type="Range" version="opset4">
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
		<layer id="1090" name="MVN_13517" type="MVN" version="opset6">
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
		<layer id="1091" name="model.encoders.0.layers.0.norm2.weight" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="4074700" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.norm2.weight">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1092" name="Multiply_13525" type="Multiply" version="opset1">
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
		<layer id="1093" name="model.encoders.0.layers.0.norm2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="48" offset="4074892" size="192" />
			<output>
				<port id="0" precision="FP32" names="model.encoders.0.layers.0.norm2.bias">
					<dim>48</dim>
				</port>
			</output>
		</layer>
		<layer id="1094" name="/encoders.0/layers.0/norm2/LayerNormalization" type="Add" version="opset1">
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
		<layer id="1095" name="Constant_13527" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="630912" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1096" name="/encoders.0/layers.0/Transpose" type="Transpose" version="opset1">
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
		<layer id="1097" name="/encoders.0/layers.0/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="4075088" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/Constant_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1098" name="/encoders.0/layers.0/Reshape" type="Reshape" version="opset1">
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
		<layer id="1099" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4075128" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1100" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4075132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1101" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4075128" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1102" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4075132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1103" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv/fq_input_0" type="FakeQuantize" version="opset1">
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
		<layer id="1104" name="Constant_101356" type="Const" version="opset1">
			<data element_type="i8" shape="48, 48, 3, 3, 3" offset="4075136" size="62208" />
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
		<layer id="1105" name="Convert_101357" type="Convert" version="opset1">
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
		<layer id="1106" name="Constant_101358" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1, 1" offset="4137344" size="192" />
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
		<layer id="1107" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv/fq_weights_1" type="Multiply" version="opset1">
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
		<layer id="1108" name="/encoders.0/layers.0/conv/conv.0/conv.0.0/Conv" type="Convolution" version="opset1">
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
		<layer id="1109" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/conv/conv.0/conv.0.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1110" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Reshape" type="Reshape" version="opset1">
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
		<layer id="1111" name="Constant_13538" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1112" name="MVN_13539" type="MVN" version="opset6">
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
		<layer id="1113" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/conv/conv.0/conv.0.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1114" name="Constant_13542" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1115" name="ShapeOf_13548" type="ShapeOf" version="opset3">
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
		<layer id="1116" name="ShapeOf_13540" type="ShapeOf" version="opset3">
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
		<layer id="1117" name="ShapeOf_13541" type="ShapeOf" version="opset3">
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
		<layer id="1118" name="Constant_13543" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1119" name="Subtract_13544" type="Subtract" version="opset1">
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
		<layer id="1120" name="Broadcast_13545" type="Broadcast" version="opset3">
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
		<layer id="1121" name="Concat_13549" type="Concat" version="opset1">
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
		<layer id="1122" name="Reshape_13550" type="Reshape" version="opset1">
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
		<layer id="1123" name="Multiply_13551" type="Multiply" version="opset1">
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
		<layer id="1124" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/conv/conv.0/conv.0.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1125" name="Constant_13552" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1126" name="ShapeOf_13558" type="ShapeOf" version="opset3">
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
		<layer id="1127" name="Constant_13553" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1128" name="Subtract_13554" type="Subtract" version="opset1">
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
		<layer id="1129" name="Broadcast_13555" type="Broadcast" version="opset3">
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
		<layer id="1130" name="Concat_13559" type="Concat" version="opset1">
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
		<layer id="1131" name="Reshape_13560" type="Reshape" version="opset1">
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
		<layer id="1132" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/InstanceNormalization" type="Add" version="opset1">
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
		<layer id="1133" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Shape" type="ShapeOf" version="opset3">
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
		<layer id="1134" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Reshape_1" type="Reshape" version="opset1">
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
		<layer id="1135" name="onnx::Mul_1466" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4137536" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1466">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1136" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Mul" type="Multiply" version="opset1">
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
		<layer id="1137" name="onnx::Add_1467" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4137728" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1467">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1138" name="/encoders.0/layers.0/conv/conv.0/conv.0.1/Add" type="Add" version="opset1">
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
		<layer id="1139" name="/encoders.0/layers.0/conv/conv.0/conv.0.2/Relu" type="ReLU" version="opset1">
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
		<layer id="1140" name="/encoders.0/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1141" name="/encoders.0/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4137920" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1142" name="/encoders.0/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1143" name="/encoders.0/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4137920" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1144" name="/encoders.0/layers.0/conv/conv.0/conv.0.2/Relu/fq_output_0" type="FakeQuantize" version="opset1">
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
		<layer id="1145" name="Constant_101360" type="Const" version="opset1">
			<data element_type="i8" shape="48, 48, 3, 3, 3" offset="4137924" size="62208" />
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
		<layer id="1146" name="Convert_101361" type="Convert" version="opset1">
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
		<layer id="1147" name="Constant_101362" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1, 1" offset="4200132" size="192" />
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
		<layer id="1148" name="/encoders.0/layers.0/conv/conv.1/conv.1.0/Conv/fq_weights_1" type="Multiply" version="opset1">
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
		<layer id="1149" name="/encoders.0/layers.0/conv/conv.1/conv.1.0/Conv" type="Convolution" version="opset1">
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
		<layer id="1150" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/conv/conv.1/conv.1.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1151" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Reshape" type="Reshape" version="opset1">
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
		<layer id="1152" name="Constant_13576" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1153" name="MVN_13577" type="MVN" version="opset6">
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
		<layer id="1154" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/conv/conv.1/conv.1.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1155" name="Constant_13580" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1156" name="ShapeOf_13586" type="ShapeOf" version="opset3">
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
		<layer id="1157" name="ShapeOf_13578" type="ShapeOf" version="opset3">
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
		<layer id="1158" name="ShapeOf_13579" type="ShapeOf" version="opset3">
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
		<layer id="1159" name="Constant_13581" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1160" name="Subtract_13582" type="Subtract" version="opset1">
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
		<layer id="1161" name="Broadcast_13583" type="Broadcast" version="opset3">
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
		<layer id="1162" name="Concat_13587" type="Concat" version="opset1">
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
		<layer id="1163" name="Reshape_13588" type="Reshape" version="opset1">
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
		<layer id="1164" name="Multiply_13589" type="Multiply" version="opset1">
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
		<layer id="1165" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/encoders.0/layers.0/conv/conv.1/conv.1.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1166" name="Constant_13590" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1167" name="ShapeOf_13596" type="ShapeOf" version="opset3">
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
		<layer id="1168" name="Constant_13591" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1169" name="Subtract_13592" type="Subtract" version="opset1">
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
		<layer id="1170" name="Broadcast_13593" type="Broadcast" version="opset3">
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
		<layer id="1171" name="Concat_13597" type="Concat" version="opset1">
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
		<layer id="1172" name="Reshape_13598" type="Reshape" version="opset1">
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
		<layer id="1173" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/InstanceNormalization" type="Add" version="opset1">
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
		<layer id="1174" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Shape" type="ShapeOf" version="opset3">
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
		<layer id="1175" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Reshape_1" type="Reshape" version="opset1">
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
		<layer id="1176" name="onnx::Mul_1468" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4200324" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1468">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1177" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Mul" type="Multiply" version="opset1">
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
		<layer id="1178" name="onnx::Add_1469" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4200516" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1469">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1179" name="/encoders.0/layers.0/conv/conv.1/conv.1.1/Add" type="Add" version="opset1">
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
		<layer id="1180" name="/encoders.0/layers.0/conv/conv.1/conv.1.2/Relu" type="ReLU" version="opset1">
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
		<layer id="1181" name="/encoders.0/layers.0/Add_2" type="Add" version="opset1">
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
		<layer id="1182" name="/encoders.0/layers.0/Shape" type="ShapeOf" version="opset3">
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
		<layer id="1183" name="/encoders.0/layers.0/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/Constant_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1184" name="/encoders.0/layers.0/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/Constant_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1185" name="Constant_13612" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1186" name="ShapeOf_13613" type="ShapeOf" version="opset3">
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
		<layer id="1187" name="Broadcast_13614" type="Broadcast" version="opset3">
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
		<layer id="1188" name="/encoders.0/layers.0/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533792" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/Constant_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1189" name="/encoders.0/layers.0/Slice" type="Slice" version="opset8">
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
		<layer id="1190" name="/encoders.0/layers.0/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533840" size="8" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/layers.0/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1191" name="/encoders.0/layers.0/Concat" type="Concat" version="opset1">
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
		<layer id="1192" name="/encoders.0/layers.0/Reshape_1" type="Reshape" version="opset1">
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
		<layer id="1193" name="/encoders.0/Constant_20" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="4200712" size="40" />
			<output>
				<port id="0" precision="I64" names="/encoders.0/Constant_20_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1194" name="/encoders.0/Reshape" type="Reshape" version="opset1">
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
		<layer id="1195" name="/head/Add" type="Add" version="opset1">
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
		<layer id="1196" name="/head/Add/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4200752" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1197" name="/head/Add/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4200756" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1198" name="/head/Add/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4200752" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1199" name="/head/Add/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4200756" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1200" name="/head/Add/fq_output_0" type="FakeQuantize" version="opset1">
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
		<layer id="1201" name="Constant_101364" type="Const" version="opset1">
			<data element_type="i8" shape="48, 48, 3, 3, 3" offset="4200760" size="62208" />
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
		<layer id="1202" name="Convert_101365" type="Convert" version="opset1">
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
		<layer id="1203" name="Constant_101366" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1, 1" offset="4262968" size="192" />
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
		<layer id="1204" name="/head/convs.0/convs.0.0/Conv/fq_weights_1" type="Multiply" version="opset1">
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
		<layer id="1205" name="/head/convs.0/convs.0.0/Conv" type="Convolution" version="opset1">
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
		<layer id="1206" name="/head/convs.0/convs.0.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/head/convs.0/convs.0.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1207" name="/head/convs.0/convs.0.1/Reshape" type="Reshape" version="opset1">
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
		<layer id="1208" name="Constant_14393" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1209" name="MVN_14394" type="MVN" version="opset6">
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
		<layer id="1210" name="/head/convs.0/convs.0.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/convs.0/convs.0.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1211" name="Constant_14397" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1212" name="ShapeOf_14403" type="ShapeOf" version="opset3">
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
		<layer id="1213" name="ShapeOf_14395" type="ShapeOf" version="opset3">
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
		<layer id="1214" name="ShapeOf_14396" type="ShapeOf" version="opset3">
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
		<layer id="1215" name="Constant_14398" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1216" name="Subtract_14399" type="Subtract" version="opset1">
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
		<layer id="1217" name="Broadcast_14400" type="Broadcast" version="opset3">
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
		<layer id="1218" name="Concat_14404" type="Concat" version="opset1">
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
		<layer id="1219" name="Reshape_14405" type="Reshape" version="opset1">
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
		<layer id="1220" name="Multiply_14406" type="Multiply" version="opset1">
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
		<layer id="1221" name="/head/convs.0/convs.0.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/convs.0/convs.0.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1222" name="Constant_14407" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1223" name="ShapeOf_14413" type="ShapeOf" version="opset3">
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
		<layer id="1224" name="Constant_14408" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1225" name="Subtract_14409" type="Subtract" version="opset1">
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
		<layer id="1226" name="Broadcast_14410" type="Broadcast" version="opset3">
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
		<layer id="1227" name="Concat_14414" type="Concat" version="opset1">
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
		<layer id="1228" name="Reshape_14415" type="Reshape" version="opset1">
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
		<layer id="1229" name="/head/convs.0/convs.0.1/InstanceNormalization" type="Add" version="opset1">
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
		<layer id="1230" name="/head/convs.0/convs.0.1/Shape" type="ShapeOf" version="opset3">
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
		<layer id="1231" name="/head/convs.0/convs.0.1/Reshape_1" type="Reshape" version="opset1">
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
		<layer id="1232" name="onnx::Mul_1682" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4263160" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1682">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1233" name="/head/convs.0/convs.0.1/Mul" type="Multiply" version="opset1">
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
		<layer id="1234" name="onnx::Add_1683" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4263352" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1683">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1235" name="/head/convs.0/convs.0.1/Add" type="Add" version="opset1">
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
		<layer id="1236" name="/head/convs.0/convs.0.2/Relu" type="ReLU" version="opset1">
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
		<layer id="1237" name="/head/convs.0/convs.0.2/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1238" name="/head/convs.0/convs.0.2/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4263544" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1239" name="/head/convs.0/convs.0.2/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1240" name="/head/convs.0/convs.0.2/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4263544" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1241" name="/head/convs.0/convs.0.2/Relu/fq_output_0" type="FakeQuantize" version="opset1">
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
		<layer id="1242" name="Constant_101368" type="Const" version="opset1">
			<data element_type="i8" shape="48, 48, 2, 2, 2" offset="4263548" size="18432" />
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
		<layer id="1243" name="Convert_101369" type="Convert" version="opset1">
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
		<layer id="1244" name="Constant_101370" type="Const" version="opset1">
			<data element_type="f32" shape="1, 48, 1, 1, 1" offset="4281980" size="192" />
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
		<layer id="1245" name="/head/final_up/final_up.0/ConvTranspose/fq_weights_1" type="Multiply" version="opset1">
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
		<layer id="1246" name="/head/final_up/final_up.0/ConvTranspose" type="ConvolutionBackpropData" version="opset1">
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
		<layer id="1247" name="/head/final_up/final_up.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="880200" size="24" />
			<output>
				<port id="0" precision="I64" names="/head/final_up/final_up.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1248" name="/head/final_up/final_up.1/Reshape" type="Reshape" version="opset1">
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
		<layer id="1249" name="Constant_14430" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1250" name="MVN_14431" type="MVN" version="opset6">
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
		<layer id="1251" name="/head/final_up/final_up.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880224" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/final_up/final_up.1/Constant_1_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1252" name="Constant_14434" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1253" name="ShapeOf_14440" type="ShapeOf" version="opset3">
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
		<layer id="1254" name="ShapeOf_14432" type="ShapeOf" version="opset3">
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
		<layer id="1255" name="ShapeOf_14433" type="ShapeOf" version="opset3">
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
		<layer id="1256" name="Constant_14435" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1257" name="Subtract_14436" type="Subtract" version="opset1">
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
		<layer id="1258" name="Broadcast_14437" type="Broadcast" version="opset3">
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
		<layer id="1259" name="Concat_14441" type="Concat" version="opset1">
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
		<layer id="1260" name="Reshape_14442" type="Reshape" version="opset1">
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
		<layer id="1261" name="Multiply_14443" type="Multiply" version="opset1">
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
		<layer id="1262" name="/head/final_up/final_up.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="16" offset="880288" size="64" />
			<output>
				<port id="0" precision="FP32" names="/head/final_up/final_up.1/Constant_2_output_0">
					<dim>16</dim>
				</port>
			</output>
		</layer>
		<layer id="1263" name="Constant_14444" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1264" name="ShapeOf_14450" type="ShapeOf" version="opset3">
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
		<layer id="1265" name="Constant_14445" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1266" name="Subtract_14446" type="Subtract" version="opset1">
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
		<layer id="1267" name="Broadcast_14447" type="Broadcast" version="opset3">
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
		<layer id="1268" name="Concat_14451" type="Concat" version="opset1">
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
		<layer id="1269" name="Reshape_14452" type="Reshape" version="opset1">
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
		<layer id="1270" name="/head/final_up/final_up.1/InstanceNormalization" type="Add" version="opset1">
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
		<layer id="1271" name="/head/final_up/final_up.1/Shape" type="ShapeOf" version="opset3">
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
		<layer id="1272" name="/head/final_up/final_up.1/Reshape_1" type="Reshape" version="opset1">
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
		<layer id="1273" name="onnx::Mul_1684" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4282172" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1684">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1274" name="/head/final_up/final_up.1/Mul" type="Multiply" version="opset1">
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
		<layer id="1275" name="onnx::Add_1685" type="Const" version="opset1">
			<data element_type="f32" shape="48, 1, 1, 1" offset="4282364" size="192" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1685">
					<dim>48</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1276" name="/head/final_up/final_up.1/Add" type="Add" version="opset1">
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
		<layer id="1277" name="/head/final_up/final_up.2/Relu" type="ReLU" version="opset1">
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
		<layer id="1278" name="/head/final_up/final_up.2/Relu/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1279" name="/head/final_up/final_up.2/Relu/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4282556" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1280" name="/head/final_up/final_up.2/Relu/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="541280" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1281" name="/head/final_up/final_up.2/Relu/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4282556" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1282" name="/head/final_up/final_up.2/Relu/fq_output_0" type="FakeQuantize" version="opset1">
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
		<layer id="1283" name="Constant_101372" type="Const" version="opset1">
			<data element_type="i8" shape="24, 48, 3, 3, 3" offset="4282560" size="31104" />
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
		<layer id="1284" name="Convert_101373" type="Convert" version="opset1">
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
		<layer id="1285" name="Constant_101374" type="Const" version="opset1">
			<data element_type="f32" shape="24, 1, 1, 1, 1" offset="4313664" size="96" />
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
		<layer id="1286" name="/head/final_conv/final_conv.0/Conv/fq_weights_1" type="Multiply" version="opset1">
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
		<layer id="1287" name="/head/final_conv/final_conv.0/Conv" type="Convolution" version="opset1">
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
		<layer id="1288" name="/head/final_conv/final_conv.1/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="4313760" size="24" />
			<output>
				<port id="0" precision="I64" names="/head/final_conv/final_conv.1/Constant_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1289" name="/head/final_conv/final_conv.1/Reshape" type="Reshape" version="opset1">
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
		<layer id="1290" name="Constant_14468" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1291" name="MVN_14469" type="MVN" version="opset6">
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
		<layer id="1292" name="/head/final_conv/final_conv.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="12" offset="4313784" size="48" />
			<output>
				<port id="0" precision="FP32" names="/head/final_conv/final_conv.1/Constant_1_output_0">
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="1293" name="Constant_14472" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1294" name="ShapeOf_14478" type="ShapeOf" version="opset3">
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
		<layer id="1295" name="ShapeOf_14470" type="ShapeOf" version="opset3">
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
		<layer id="1296" name="ShapeOf_14471" type="ShapeOf" version="opset3">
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
		<layer id="1297" name="Constant_14473" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1298" name="Subtract_14474" type="Subtract" version="opset1">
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
		<layer id="1299" name="Broadcast_14475" type="Broadcast" version="opset3">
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
		<layer id="1300" name="Concat_14479" type="Concat" version="opset1">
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
		<layer id="1301" name="Reshape_14480" type="Reshape" version="opset1">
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
		<layer id="1302" name="Multiply_14481" type="Multiply" version="opset1">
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
		<layer id="1303" name="/head/final_conv/final_conv.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="12" offset="4313832" size="48" />
			<output>
				<port id="0" precision="FP32" names="/head/final_conv/final_conv.1/Constant_2_output_0">
					<dim>12</dim>
				</port>
			</output>
		</layer>
		<layer id="1304" name="Constant_14482" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1305" name="ShapeOf_14488" type="ShapeOf" version="opset3">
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
		<layer id="1306" name="Constant_14483" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="534232" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1307" name="Subtract_14484" type="Subtract" version="opset1">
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
		<layer id="1308" name="Broadcast_14485" type="Broadcast" version="opset3">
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
		<layer id="1309" name="Concat_14489" type="Concat" version="opset1">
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
		<layer id="1310" name="Reshape_14490" type="Reshape" version="opset1">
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
		<layer id="1311" name="/head/final_conv/final_conv.1/InstanceNormalization" type="Add" version="opset1">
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
		<layer id="1312" name="/head/final_conv/final_conv.1/Shape" type="ShapeOf" version="opset3">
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
		<layer id="1313" name="/head/final_conv/final_conv.1/Reshape_1" type="Reshape" version="opset1">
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
		<layer id="1314" name="onnx::Mul_1686" type="Const" version="opset1">
			<data element_type="f32" shape="24, 1, 1, 1" offset="4313880" size="96" />
			<output>
				<port id="0" precision="FP32" names="onnx::Mul_1686">
					<dim>24</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1315" name="/head/final_conv/final_conv.1/Mul" type="Multiply" version="opset1">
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
		<layer id="1316" name="onnx::Add_1687" type="Const" version="opset1">
			<data element_type="f32" shape="24, 1, 1, 1" offset="4313976" size="96" />
			<output>
				<port id="0" precision="FP32" names="onnx::Add_1687">
					<dim>24</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1317" name="/head/final_conv/final_conv.1/Add" type="Add" version="opset1">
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
		<layer id="1318" name="/head/final_conv/final_conv.2/Relu" type="ReLU" version="opset1">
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
		<layer id="1319" name="model.head.final_classifier.weight" type="Const" version="opset1">
			<data element_type="f32" shape="17, 24, 1, 1, 1" offset="4314072" size="1632" />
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
		<layer id="1320" name="/head/final_classifier/Conv" type="Convolution" version="opset1">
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
		<layer id="1321" name="/Softmax" type="SoftMax" version="opset8">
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
		<layer id="1322" name="Constant_14503" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1323" name="/ReduceMax" type="ReduceMax" version="opset1">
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
		<layer id="1324" name="/Constant" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="4315704" size="4" />
			<output>
				<port id="0" precision="FP32" names="/Constant_output_0" />
			</output>
		</layer>
		<layer id="1325" name="/Mul" type="Multiply" version="opset1">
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
		<layer id="1326" name="/Round" type="Round" version="opset5">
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
		<layer id="1327" name="confidence" type="Convert" version="opset1">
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
		<layer id="1328" name="Constant_14505" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1329" name="TopK_14506" type="TopK" version="opset11">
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
		<layer id="1330" name="Constant_14507" type="Const" version="opset1">
			<data element_type="u64" shape="" offset="533824" size="8" />
			<output>
				<port id="0" precision="U64" />
			</output>
		</layer>
		<layer id="1331" name="/ArgMax" type="Squeeze" version="opset1">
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
		<layer id="1332" name="labels" type="Convert" version="opset1">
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
		<layer id="1333" name="labels/sink_port_0" type="Result" version="opset1" output_names="labels">
			<input>
				<port id="0" precision="U8">
					<dim>1</dim>
					<dim>100</dim>
					<dim>100</dim>
					<dim>8</dim>
				</port>
			</input>
		</layer>
		<layer id="1334" name="confidence/sink_port_0" type="Result" version="opset1" output_names="confidence">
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
		<edge from-layer="0" from-port="0" to-layer="841" to-port="0" />
		<edge from-layer="0" from-port="0" to-layer="824" to-port="0" />
		<edge from-layer="1" from-port="0" to-layer="53" to-port="0" />
		<edge from-layer="1" from-port="0" to-layer="36" to-port="0" />
		<edge from-layer="2" from-port="0" to-layer="891" to-port="0" />
		<edge from-layer="2" from-port="0" to-layer="103" to-port="0" />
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
		<edge from-layer="26" from-port="0" to-layer="32" to-port="0" />
		<edge from-layer="26" from-port="0" to-layer="33" to-port="2" />
		<edge from-layer="27" from-port="0" to-layer="29" to-port="0" />
		<edge from-layer="28" from-port="0" to-layer="29" to-port="1" />
		<edge from-layer="29" from-port="2" to-layer="31" to-port="0" />
		<edge from-layer="29" from-port="2" to-layer="33" to-port="1" />
		<edge from-layer="30" from-port="0" to-layer="31" to-port="1" />
		<edge from-layer="31" from-port="2" to-layer="32" to-port="1" />
		<edge from-layer="32" from-port="2" to-layer="33" to-port="0" />
		<edge from-layer="33" from-port="3" to-layer="34" to-port="1" />
		<edge from-layer="34" from-port="2" to-layer="270" to-port="0" />
		<edge from-layer="34" from-port="2" to-layer="216" to-port="0" />
		<edge from-layer="34" from-port="2" to-layer="174" to-port="0" />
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
		<edge from-layer="45" from-port="0" to-layer="51" to-port="1" />
		<edge from-layer="45" from-port="0" to-layer="48" to-port="0" />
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
		<edge from-layer="58" from-port="5" to-layer="63" to-port="0" />
		<edge from-layer="58" from-port="5" to-layer="420" to-port="0" />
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
		<edge from-layer="95" from-port="3" to-layer="97" to-port="2" />
		<edge from-layer="95" from-port="2" to-layer="97" to-port="1" />
		<edge from-layer="96" from-port="0" to-layer="97" to-port="3" />
		<edge from-layer="97" from-port="4" to-layer="99" to-port="0" />
		<edge from-layer="98" from-port="0" to-layer="99" to-port="1" />
		<edge from-layer="99" from-port="2" to-layer="101" to-port="0" />
		<edge from-layer="100" from-port="0" to-layer="101" to-port="1" />
		<edge from-layer="101" from-port="2" to-layer="213" to-port="0" />
		<edge from-layer="102" from-port="0" to-layer="103" to-port="1" />
		<edge from-layer="103" from-port="2" to-layer="113" to-port="0" />
		<edge from-layer="103" from-port="2" to-layer="106" to-port="0" />
		<edge from-layer="104" from-port="0" to-layer="893" to-port="1" />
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
		<edge from-layer="123" from-port="0" to-layer="911" to-port="1" />
		<edge from-layer="123" from-port="0" to-layer="964" to-port="1" />
		<edge from-layer="123" from-port="0" to-layer="484" to-port="1" />
		<edge from-layer="123" from-port="0" to-layer="182" to-port="1" />
		<edge from-layer="123" from-port="0" to-layer="125" to-port="1" />
		<edge from-layer="124" from-port="0" to-layer="125" to-port="2" />
		<edge from-layer="125" from-port="3" to-layer="127" to-port="0" />
		<edge from-layer="125" from-port="3" to-layer="129" to-port="0" />
		<edge from-layer="126" from-port="0" to-layer="127" to-port="1" />
		<edge from-layer="127" from-port="2" to-layer="130" to-port="0" />
		<edge from-layer="128" from-port="0" to-layer="129" to-port="1" />
		<edge from-layer="129" from-port="2" to-layer="130" to-port="1" />
		<edge from-layer="130" from-port="2" to-layer="136" to-port="0" />
		<edge from-layer="131" from-port="0" to-layer="918" to-port="1" />
		<edge from-layer="131" from-port="0" to-layer="201" to-port="1" />
		<edge from-layer="131" from-port="0" to-layer="133" to-port="1" />
		<edge from-layer="131" from-port="0" to-layer="498" to-port="1" />
		<edge from-layer="131" from-port="0" to-layer="983" to-port="1" />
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
		<edge from-layer="143" from-port="2" to-layer="926" to-port="1" />
		<edge from-layer="143" from-port="2" to-layer="144" to-port="1" />
		<edge from-layer="144" from-port="2" to-layer="221" to-port="0" />
		<edge from-layer="144" from-port="2" to-layer="145" to-port="0" />
		<edge from-layer="145" from-port="1" to-layer="147" to-port="0" />
		<edge from-layer="146" from-port="0" to-layer="147" to-port="1" />
		<edge from-layer="147" from-port="2" to-layer="149" to-port="0" />
		<edge from-layer="148" from-port="0" to-layer="149" to-port="1" />
		<edge from-layer="149" from-port="2" to-layer="151" to-port="0" />
		<edge from-layer="150" from-port="0" to-layer="151" to-port="1" />
		<edge from-layer="151" from-port="3" to-layer="460" to-port="0" />
		<edge from-layer="151" from-port="3" to-layer="221" to-port="1" />
		<edge from-layer="151" from-port="3" to-layer="158" to-port="0" />
		<edge from-layer="151" from-port="3" to-layer="153" to-port="0" />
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
		<edge from-layer="162" from-port="2" to-layer="167" to-port="1" />
		<edge from-layer="162" from-port="2" to-layer="164" to-port="0" />
		<edge from-layer="163" from-port="0" to-layer="164" to-port="1" />
		<edge from-layer="164" from-port="2" to-layer="165" to-port="1" />
		<edge from-layer="165" from-port="2" to-layer="167" to-port="0" />
		<edge from-layer="166" from-port="0" to-layer="167" to-port="2" />
		<edge from-layer="167" from-port="3" to-layer="168" to-port="1" />
		<edge from-layer="168" from-port="2" to-layer="169" to-port="1" />
		<edge from-layer="169" from-port="2" to-layer="465" to-port="0" />
		<edge from-layer="169" from-port="2" to-layer="171" to-port="0" />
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
		<edge from-layer="186" from-port="2" to-layer="236" to-port="0" />
		<edge from-layer="186" from-port="2" to-layer="234" to-port="0" />
		<edge from-layer="187" from-port="2" to-layer="189" to-port="0" />
		<edge from-layer="188" from-port="0" to-layer="189" to-port="1" />
		<edge from-layer="189" from-port="2" to-layer="195" to-port="0" />
		<edge from-layer="190" from-port="0" to-layer="192" to-port="0" />
		<edge from-layer="191" from-port="0" to-layer="192" to-port="1" />
		<edge from-layer="192" from-port="2" to-layer="194" to-port="0" />
		<edge from-layer="193" from-port="0" to-layer="194" to-port="1" />
		<edge from-layer="194" from-port="2" to-layer="195" to-port="1" />
		<edge from-layer="194" from-port="2" to-layer="492" to-port="1" />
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
		<edge from-layer="222" from-port="1" to-layer="226" to-port="0" />
		<edge from-layer="222" from-port="1" to-layer="229" to-port="0" />
		<edge from-layer="223" from-port="0" to-layer="228" to-port="0" />
		<edge from-layer="224" from-port="0" to-layer="227" to-port="0" />
		<edge from-layer="225" from-port="0" to-layer="1007" to-port="1" />
		<edge from-layer="225" from-port="0" to-layer="226" to-port="1" />
		<edge from-layer="226" from-port="2" to-layer="560" to-port="0" />
		<edge from-layer="226" from-port="2" to-layer="227" to-port="1" />
		<edge from-layer="226" from-port="2" to-layer="265" to-port="0" />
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
		<edge from-layer="245" from-port="0" to-layer="1026" to-port="1" />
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
		<edge from-layer="332" from-port="2" to-layer="336" to-port="0" />
		<edge from-layer="332" from-port="2" to-layer="343" to-port="0" />
		<edge from-layer="333" from-port="0" to-layer="342" to-port="0" />
		<edge from-layer="333" from-port="0" to-layer="335" to-port="0" />
		<edge from-layer="334" from-port="0" to-layer="340" to-port="0" />
		<edge from-layer="334" from-port="0" to-layer="341" to-port="0" />
		<edge from-layer="335" from-port="1" to-layer="341" to-port="1" />
		<edge from-layer="336" from-port="1" to-layer="337" to-port="0" />
		<edge from-layer="337" from-port="1" to-layer="339" to-port="0" />
		<edge from-layer="337" from-port="1" to-layer="348" to-port="0" />
		<edge from-layer="338" from-port="0" to-layer="339" to-port="1" />
		<edge from-layer="339" from-port="2" to-layer="340" to-port="1" />
		<edge from-layer="340" from-port="2" to-layer="341" to-port="2" />
		<edge from-layer="341" from-port="3" to-layer="342" to-port="1" />
		<edge from-layer="342" from-port="2" to-layer="343" to-port="1" />
		<edge from-layer="343" from-port="2" to-layer="352" to-port="0" />
		<edge from-layer="344" from-port="0" to-layer="351" to-port="0" />
		<edge from-layer="344" from-port="0" to-layer="346" to-port="0" />
		<edge from-layer="345" from-port="0" to-layer="350" to-port="0" />
		<edge from-layer="345" from-port="0" to-layer="349" to-port="0" />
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
		<edge from-layer="369" from-port="2" to-layer="371" to-port="0" />
		<edge from-layer="369" from-port="2" to-layer="394" to-port="0" />
		<edge from-layer="370" from-port="0" to-layer="371" to-port="1" />
		<edge from-layer="371" from-port="2" to-layer="373" to-port="0" />
		<edge from-layer="372" from-port="0" to-layer="373" to-port="1" />
		<edge from-layer="373" from-port="2" to-layer="384" to-port="0" />
		<edge from-layer="373" from-port="2" to-layer="377" to-port="0" />
		<edge from-layer="374" from-port="0" to-layer="376" to-port="0" />
		<edge from-layer="374" from-port="0" to-layer="383" to-port="0" />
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
		<edge from-layer="385" from-port="0" to-layer="387" to-port="0" />
		<edge from-layer="385" from-port="0" to-layer="392" to-port="0" />
		<edge from-layer="386" from-port="0" to-layer="390" to-port="0" />
		<edge from-layer="386" from-port="0" to-layer="391" to-port="0" />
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
		<edge from-layer="401" from-port="2" to-layer="402" to-port="0" />
		<edge from-layer="401" from-port="2" to-layer="412" to-port="0" />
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
		<edge from-layer="414" from-port="2" to-layer="516" to-port="0" />
		<edge from-layer="414" from-port="2" to-layer="565" to-port="0" />
		<edge from-layer="414" from-port="2" to-layer="471" to-port="0" />
		<edge from-layer="415" from-port="0" to-layer="558" to-port="0" />
		<edge from-layer="416" from-port="0" to-layer="417" to-port="0" />
		<edge from-layer="417" from-port="1" to-layer="419" to-port="0" />
		<edge from-layer="418" from-port="0" to-layer="419" to-port="1" />
		<edge from-layer="419" from-port="2" to-layer="420" to-port="1" />
		<edge from-layer="420" from-port="2" to-layer="424" to-port="0" />
		<edge from-layer="420" from-port="2" to-layer="431" to-port="0" />
		<edge from-layer="421" from-port="0" to-layer="430" to-port="0" />
		<edge from-layer="421" from-port="0" to-layer="423" to-port="0" />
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
		<edge from-layer="452" from-port="3" to-layer="454" to-port="2" />
		<edge from-layer="452" from-port="2" to-layer="454" to-port="1" />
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
		<edge from-layer="482" from-port="2" to-layer="484" to-port="0" />
		<edge from-layer="482" from-port="2" to-layer="498" to-port="0" />
		<edge from-layer="483" from-port="0" to-layer="484" to-port="2" />
		<edge from-layer="484" from-port="3" to-layer="486" to-port="0" />
		<edge from-layer="485" from-port="0" to-layer="486" to-port="1" />
		<edge from-layer="486" from-port="2" to-layer="488" to-port="0" />
		<edge from-layer="487" from-port="0" to-layer="488" to-port="1" />
		<edge from-layer="488" from-port="2" to-layer="530" to-port="0" />
		<edge from-layer="488" from-port="2" to-layer="489" to-port="1" />
		<edge from-layer="488" from-port="2" to-layer="532" to-port="0" />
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
		<edge from-layer="613" from-port="2" to-layer="696" to-port="0" />
		<edge from-layer="613" from-port="2" to-layer="618" to-port="0" />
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
		<edge from-layer="627" from-port="2" to-layer="631" to-port="0" />
		<edge from-layer="627" from-port="2" to-layer="638" to-port="0" />
		<edge from-layer="628" from-port="0" to-layer="637" to-port="0" />
		<edge from-layer="628" from-port="0" to-layer="630" to-port="0" />
		<edge from-layer="629" from-port="0" to-layer="635" to-port="0" />
		<edge from-layer="629" from-port="0" to-layer="636" to-port="0" />
		<edge from-layer="630" from-port="1" to-layer="636" to-port="1" />
		<edge from-layer="631" from-port="1" to-layer="632" to-port="0" />
		<edge from-layer="632" from-port="1" to-layer="643" to-port="0" />
		<edge from-layer="632" from-port="1" to-layer="634" to-port="0" />
		<edge from-layer="633" from-port="0" to-layer="634" to-port="1" />
		<edge from-layer="634" from-port="2" to-layer="635" to-port="1" />
		<edge from-layer="635" from-port="2" to-layer="636" to-port="2" />
		<edge from-layer="636" from-port="3" to-layer="637" to-port="1" />
		<edge from-layer="637" from-port="2" to-layer="638" to-port="1" />
		<edge from-layer="638" from-port="2" to-layer="647" to-port="0" />
		<edge from-layer="639" from-port="0" to-layer="641" to-port="0" />
		<edge from-layer="639" from-port="0" to-layer="646" to-port="0" />
		<edge from-layer="640" from-port="0" to-layer="644" to-port="0" />
		<edge from-layer="640" from-port="0" to-layer="645" to-port="0" />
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
		<edge from-layer="664" from-port="2" to-layer="666" to-port="0" />
		<edge from-layer="664" from-port="2" to-layer="689" to-port="0" />
		<edge from-layer="665" from-port="0" to-layer="666" to-port="1" />
		<edge from-layer="666" from-port="2" to-layer="668" to-port="0" />
		<edge from-layer="667" from-port="0" to-layer="668" to-port="1" />
		<edge from-layer="668" from-port="2" to-layer="679" to-port="0" />
		<edge from-layer="668" from-port="2" to-layer="672" to-port="0" />
		<edge from-layer="669" from-port="0" to-layer="671" to-port="0" />
		<edge from-layer="669" from-port="0" to-layer="678" to-port="0" />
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
		<edge from-layer="698" from-port="0" to-layer="704" to-port="1" />
		<edge from-layer="698" from-port="0" to-layer="701" to-port="0" />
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
		<edge from-layer="710" from-port="0" to-layer="714" to-port="1" />
		<edge from-layer="711" from-port="0" to-layer="714" to-port="2" />
		<edge from-layer="712" from-port="0" to-layer="714" to-port="3" />
		<edge from-layer="713" from-port="0" to-layer="714" to-port="4" />
		<edge from-layer="714" from-port="5" to-layer="719" to-port="0" />
		<edge from-layer="715" from-port="0" to-layer="716" to-port="0" />
		<edge from-layer="716" from-port="1" to-layer="718" to-port="0" />
		<edge from-layer="717" from-port="0" to-layer="718" to-port="1" />
		<edge from-layer="718" from-port="2" to-layer="719" to-port="1" />
		<edge from-layer="719" from-port="2" to-layer="744" to-port="0" />
		<edge from-layer="719" from-port="2" to-layer="721" to-port="0" />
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
		<edge from-layer="735" from-port="0" to-layer="742" to-port="0" />
		<edge from-layer="735" from-port="0" to-layer="737" to-port="0" />
		<edge from-layer="736" from-port="0" to-layer="741" to-port="0" />
		<edge from-layer="736" from-port="0" to-layer="740" to-port="0" />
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
		<edge from-layer="747" from-port="2" to-layer="749" to-port="0" />
		<edge from-layer="748" from-port="0" to-layer="749" to-port="1" />
		<edge from-layer="749" from-port="2" to-layer="750" to-port="0" />
		<edge from-layer="750" from-port="1" to-layer="755" to-port="0" />
		<edge from-layer="751" from-port="0" to-layer="755" to-port="1" />
		<edge from-layer="752" from-port="0" to-layer="755" to-port="2" />
		<edge from-layer="753" from-port="0" to-layer="755" to-port="3" />
		<edge from-layer="754" from-port="0" to-layer="755" to-port="4" />
		<edge from-layer="755" from-port="5" to-layer="760" to-port="0" />
		<edge from-layer="756" from-port="0" to-layer="757" to-port="0" />
		<edge from-layer="757" from-port="1" to-layer="759" to-port="0" />
		<edge from-layer="758" from-port="0" to-layer="759" to-port="1" />
		<edge from-layer="759" from-port="2" to-layer="760" to-port="1" />
		<edge from-layer="760" from-port="2" to-layer="785" to-port="0" />
		<edge from-layer="760" from-port="2" to-layer="762" to-port="0" />
		<edge from-layer="761" from-port="0" to-layer="762" to-port="1" />
		<edge from-layer="762" from-port="2" to-layer="764" to-port="0" />
		<edge from-layer="763" from-port="0" to-layer="764" to-port="1" />
		<edge from-layer="764" from-port="2" to-layer="775" to-port="0" />
		<edge from-layer="764" from-port="2" to-layer="768" to-port="0" />
		<edge from-layer="765" from-port="0" to-layer="774" to-port="0" />
		<edge from-layer="765" from-port="0" to-layer="767" to-port="0" />
		<edge from-layer="766" from-port="0" to-layer="773" to-port="0" />
		<edge from-layer="766" from-port="0" to-layer="772" to-port="0" />
		<edge from-layer="767" from-port="1" to-layer="773" to-port="1" />
		<edge from-layer="768" from-port="1" to-layer="769" to-port="0" />
		<edge from-layer="769" from-port="1" to-layer="780" to-port="0" />
		<edge from-layer="769" from-port="1" to-layer="771" to-port="0" />
		<edge from-layer="770" from-port="0" to-layer="771" to-port="1" />
		<edge from-layer="771" from-port="2" to-layer="772" to-port="1" />
		<edge from-layer="772" from-port="2" to-layer="773" to-port="2" />
		<edge from-layer="773" from-port="3" to-layer="774" to-port="1" />
		<edge from-layer="774" from-port="2" to-layer="775" to-port="1" />
		<edge from-layer="775" from-port="2" to-layer="784" to-port="0" />
		<edge from-layer="776" from-port="0" to-layer="783" to-port="0" />
		<edge from-layer="776" from-port="0" to-layer="778" to-port="0" />
		<edge from-layer="777" from-port="0" to-layer="782" to-port="0" />
		<edge from-layer="777" from-port="0" to-layer="781" to-port="0" />
		<edge from-layer="778" from-port="1" to-layer="782" to-port="1" />
		<edge from-layer="779" from-port="0" to-layer="780" to-port="1" />
		<edge from-layer="780" from-port="2" to-layer="781" to-port="1" />
		<edge from-layer="781" from-port="2" to-layer="782" to-port="2" />
		<edge from-layer="782" from-port="3" to-layer="783" to-port="1" />
		<edge from-layer="783" from-port="2" to-layer="784" to-port="1" />
		<edge from-layer="784" from-port="2" to-layer="786" to-port="0" />
		<edge from-layer="785" from-port="1" to-layer="786" to-port="1" />
		<edge from-layer="786" from-port="2" to-layer="788" to-port="0" />
		<edge from-layer="787" from-port="0" to-layer="788" to-port="1" />
		<edge from-layer="788" from-port="2" to-layer="790" to-port="0" />
		<edge from-layer="789" from-port="0" to-layer="790" to-port="1" />
		<edge from-layer="790" from-port="2" to-layer="791" to-port="0" />
		<edge from-layer="791" from-port="1" to-layer="1195" to-port="0" />
		<edge from-layer="792" from-port="0" to-layer="811" to-port="0" />
		<edge from-layer="793" from-port="0" to-layer="795" to-port="0" />
		<edge from-layer="794" from-port="0" to-layer="795" to-port="1" />
		<edge from-layer="795" from-port="2" to-layer="797" to-port="0" />
		<edge from-layer="796" from-port="0" to-layer="797" to-port="1" />
		<edge from-layer="797" from-port="2" to-layer="801" to-port="0" />
		<edge from-layer="798" from-port="0" to-layer="800" to-port="0" />
		<edge from-layer="799" from-port="0" to-layer="800" to-port="1" />
		<edge from-layer="800" from-port="2" to-layer="801" to-port="1" />
		<edge from-layer="801" from-port="2" to-layer="802" to-port="0" />
		<edge from-layer="802" from-port="1" to-layer="804" to-port="0" />
		<edge from-layer="803" from-port="0" to-layer="804" to-port="1" />
		<edge from-layer="804" from-port="2" to-layer="806" to-port="0" />
		<edge from-layer="805" from-port="0" to-layer="806" to-port="1" />
		<edge from-layer="806" from-port="2" to-layer="810" to-port="0" />
		<edge from-layer="807" from-port="0" to-layer="809" to-port="0" />
		<edge from-layer="808" from-port="0" to-layer="809" to-port="1" />
		<edge from-layer="809" from-port="2" to-layer="810" to-port="1" />
		<edge from-layer="810" from-port="2" to-layer="811" to-port="1" />
		<edge from-layer="811" from-port="2" to-layer="813" to-port="0" />
		<edge from-layer="812" from-port="0" to-layer="813" to-port="1" />
		<edge from-layer="813" from-port="2" to-layer="822" to-port="0" />
		<edge from-layer="814" from-port="0" to-layer="821" to-port="2" />
		<edge from-layer="814" from-port="0" to-layer="820" to-port="0" />
		<edge from-layer="815" from-port="0" to-layer="817" to-port="0" />
		<edge from-layer="816" from-port="0" to-layer="817" to-port="1" />
		<edge from-layer="817" from-port="2" to-layer="821" to-port="1" />
		<edge from-layer="817" from-port="2" to-layer="819" to-port="0" />
		<edge from-layer="818" from-port="0" to-layer="819" to-port="1" />
		<edge from-layer="819" from-port="2" to-layer="820" to-port="1" />
		<edge from-layer="820" from-port="2" to-layer="821" to-port="0" />
		<edge from-layer="821" from-port="3" to-layer="822" to-port="1" />
		<edge from-layer="822" from-port="2" to-layer="1050" to-port="0" />
		<edge from-layer="822" from-port="2" to-layer="956" to-port="0" />
		<edge from-layer="822" from-port="2" to-layer="998" to-port="0" />
		<edge from-layer="823" from-port="0" to-layer="1043" to-port="0" />
		<edge from-layer="824" from-port="1" to-layer="839" to-port="0" />
		<edge from-layer="824" from-port="1" to-layer="831" to-port="0" />
		<edge from-layer="825" from-port="0" to-layer="831" to-port="1" />
		<edge from-layer="825" from-port="0" to-layer="828" to-port="0" />
		<edge from-layer="826" from-port="0" to-layer="831" to-port="2" />
		<edge from-layer="827" from-port="0" to-layer="829" to-port="0" />
		<edge from-layer="828" from-port="1" to-layer="829" to-port="1" />
		<edge from-layer="829" from-port="2" to-layer="831" to-port="3" />
		<edge from-layer="830" from-port="0" to-layer="831" to-port="4" />
		<edge from-layer="831" from-port="5" to-layer="840" to-port="0" />
		<edge from-layer="832" from-port="0" to-layer="840" to-port="1" />
		<edge from-layer="833" from-port="0" to-layer="836" to-port="0" />
		<edge from-layer="833" from-port="0" to-layer="839" to-port="1" />
		<edge from-layer="834" from-port="0" to-layer="839" to-port="2" />
		<edge from-layer="835" from-port="0" to-layer="837" to-port="0" />
		<edge from-layer="836" from-port="1" to-layer="837" to-port="1" />
		<edge from-layer="837" from-port="2" to-layer="839" to-port="3" />
		<edge from-layer="838" from-port="0" to-layer="839" to-port="4" />
		<edge from-layer="839" from-port="5" to-layer="840" to-port="2" />
		<edge from-layer="840" from-port="3" to-layer="841" to-port="1" />
		<edge from-layer="841" from-port="2" to-layer="846" to-port="0" />
		<edge from-layer="842" from-port="0" to-layer="846" to-port="1" />
		<edge from-layer="843" from-port="0" to-layer="846" to-port="2" />
		<edge from-layer="844" from-port="0" to-layer="846" to-port="3" />
		<edge from-layer="845" from-port="0" to-layer="846" to-port="4" />
		<edge from-layer="846" from-port="5" to-layer="851" to-port="0" />
		<edge from-layer="847" from-port="0" to-layer="848" to-port="0" />
		<edge from-layer="848" from-port="1" to-layer="850" to-port="0" />
		<edge from-layer="849" from-port="0" to-layer="850" to-port="1" />
		<edge from-layer="850" from-port="2" to-layer="851" to-port="1" />
		<edge from-layer="851" from-port="2" to-layer="862" to-port="0" />
		<edge from-layer="851" from-port="2" to-layer="855" to-port="0" />
		<edge from-layer="852" from-port="0" to-layer="861" to-port="0" />
		<edge from-layer="852" from-port="0" to-layer="854" to-port="0" />
		<edge from-layer="853" from-port="0" to-layer="860" to-port="0" />
		<edge from-layer="853" from-port="0" to-layer="859" to-port="0" />
		<edge from-layer="854" from-port="1" to-layer="860" to-port="1" />
		<edge from-layer="855" from-port="1" to-layer="856" to-port="0" />
		<edge from-layer="856" from-port="1" to-layer="858" to-port="0" />
		<edge from-layer="857" from-port="0" to-layer="858" to-port="1" />
		<edge from-layer="858" from-port="2" to-layer="859" to-port="1" />
		<edge from-layer="859" from-port="2" to-layer="860" to-port="2" />
		<edge from-layer="860" from-port="3" to-layer="861" to-port="1" />
		<edge from-layer="861" from-port="2" to-layer="862" to-port="1" />
		<edge from-layer="862" from-port="2" to-layer="864" to-port="0" />
		<edge from-layer="863" from-port="0" to-layer="864" to-port="1" />
		<edge from-layer="864" from-port="2" to-layer="885" to-port="0" />
		<edge from-layer="865" from-port="0" to-layer="869" to-port="0" />
		<edge from-layer="866" from-port="0" to-layer="868" to-port="0" />
		<edge from-layer="867" from-port="0" to-layer="868" to-port="1" />
		<edge from-layer="868" from-port="2" to-layer="869" to-port="1" />
		<edge from-layer="869" from-port="2" to-layer="871" to-port="0" />
		<edge from-layer="870" from-port="0" to-layer="871" to-port="1" />
		<edge from-layer="871" from-port="2" to-layer="876" to-port="0" />
		<edge from-layer="872" from-port="0" to-layer="876" to-port="1" />
		<edge from-layer="873" from-port="0" to-layer="876" to-port="2" />
		<edge from-layer="874" from-port="0" to-layer="876" to-port="3" />
		<edge from-layer="875" from-port="0" to-layer="876" to-port="4" />
		<edge from-layer="876" from-port="5" to-layer="878" to-port="0" />
		<edge from-layer="877" from-port="0" to-layer="878" to-port="1" />
		<edge from-layer="878" from-port="2" to-layer="880" to-port="0" />
		<edge from-layer="879" from-port="0" to-layer="880" to-port="1" />
		<edge from-layer="880" from-port="2" to-layer="881" to-port="0" />
		<edge from-layer="881" from-port="1" to-layer="883" to-port="0" />
		<edge from-layer="882" from-port="0" to-layer="883" to-port="1" />
		<edge from-layer="883" from-port="3" to-layer="885" to-port="2" />
		<edge from-layer="883" from-port="2" to-layer="885" to-port="1" />
		<edge from-layer="884" from-port="0" to-layer="885" to-port="3" />
		<edge from-layer="885" from-port="4" to-layer="887" to-port="0" />
		<edge from-layer="886" from-port="0" to-layer="887" to-port="1" />
		<edge from-layer="887" from-port="2" to-layer="889" to-port="0" />
		<edge from-layer="888" from-port="0" to-layer="889" to-port="1" />
		<edge from-layer="889" from-port="2" to-layer="995" to-port="0" />
		<edge from-layer="890" from-port="0" to-layer="891" to-port="1" />
		<edge from-layer="891" from-port="2" to-layer="900" to-port="0" />
		<edge from-layer="891" from-port="2" to-layer="893" to-port="0" />
		<edge from-layer="892" from-port="0" to-layer="893" to-port="2" />
		<edge from-layer="893" from-port="3" to-layer="903" to-port="1" />
		<edge from-layer="893" from-port="3" to-layer="895" to-port="0" />
		<edge from-layer="894" from-port="0" to-layer="895" to-port="1" />
		<edge from-layer="895" from-port="2" to-layer="925" to-port="0" />
		<edge from-layer="896" from-port="0" to-layer="900" to-port="1" />
		<edge from-layer="897" from-port="0" to-layer="900" to-port="2" />
		<edge from-layer="898" from-port="0" to-layer="900" to-port="3" />
		<edge from-layer="899" from-port="0" to-layer="900" to-port="4" />
		<edge from-layer="900" from-port="5" to-layer="907" to-port="0" />
		<edge from-layer="901" from-port="0" to-layer="904" to-port="0" />
		<edge from-layer="902" from-port="0" to-layer="903" to-port="0" />
		<edge from-layer="903" from-port="2" to-layer="904" to-port="1" />
		<edge from-layer="904" from-port="2" to-layer="906" to-port="0" />
		<edge from-layer="905" from-port="0" to-layer="906" to-port="1" />
		<edge from-layer="906" from-port="2" to-layer="907" to-port="1" />
		<edge from-layer="907" from-port="2" to-layer="909" to-port="0" />
		<edge from-layer="908" from-port="0" to-layer="909" to-port="1" />
		<edge from-layer="909" from-port="2" to-layer="911" to-port="0" />
		<edge from-layer="909" from-port="2" to-layer="918" to-port="0" />
		<edge from-layer="909" from-port="2" to-layer="951" to-port="0" />
		<edge from-layer="910" from-port="0" to-layer="911" to-port="2" />
		<edge from-layer="911" from-port="3" to-layer="913" to-port="0" />
		<edge from-layer="911" from-port="3" to-layer="915" to-port="0" />
		<edge from-layer="912" from-port="0" to-layer="913" to-port="1" />
		<edge from-layer="913" from-port="2" to-layer="916" to-port="0" />
		<edge from-layer="914" from-port="0" to-layer="915" to-port="1" />
		<edge from-layer="915" from-port="2" to-layer="916" to-port="1" />
		<edge from-layer="916" from-port="2" to-layer="921" to-port="0" />
		<edge from-layer="917" from-port="0" to-layer="918" to-port="2" />
		<edge from-layer="918" from-port="3" to-layer="923" to-port="0" />
		<edge from-layer="918" from-port="3" to-layer="920" to-port="0" />
		<edge from-layer="919" from-port="0" to-layer="920" to-port="1" />
		<edge from-layer="920" from-port="2" to-layer="921" to-port="1" />
		<edge from-layer="921" from-port="2" to-layer="924" to-port="0" />
		<edge from-layer="922" from-port="0" to-layer="923" to-port="1" />
		<edge from-layer="923" from-port="2" to-layer="924" to-port="1" />
		<edge from-layer="924" from-port="2" to-layer="925" to-port="1" />
		<edge from-layer="925" from-port="2" to-layer="926" to-port="0" />
		<edge from-layer="926" from-port="2" to-layer="1003" to-port="0" />
		<edge from-layer="926" from-port="2" to-layer="927" to-port="0" />
		<edge from-layer="927" from-port="1" to-layer="929" to-port="0" />
		<edge from-layer="928" from-port="0" to-layer="929" to-port="1" />
		<edge from-layer="929" from-port="2" to-layer="931" to-port="0" />
		<edge from-layer="930" from-port="0" to-layer="931" to-port="1" />
		<edge from-layer="931" from-port="2" to-layer="933" to-port="0" />
		<edge from-layer="932" from-port="0" to-layer="933" to-port="1" />
		<edge from-layer="933" from-port="3" to-layer="1003" to-port="1" />
		<edge from-layer="933" from-port="3" to-layer="935" to-port="0" />
		<edge from-layer="933" from-port="3" to-layer="940" to-port="0" />
		<edge from-layer="934" from-port="0" to-layer="935" to-port="1" />
		<edge from-layer="935" from-port="2" to-layer="937" to-port="0" />
		<edge from-layer="936" from-port="0" to-layer="937" to-port="1" />
		<edge from-layer="937" from-port="2" to-layer="938" to-port="0" />
		<edge from-layer="938" from-port="1" to-layer="969" to-port="0" />
		<edge from-layer="939" from-port="0" to-layer="940" to-port="1" />
		<edge from-layer="940" from-port="2" to-layer="950" to-port="0" />
		<edge from-layer="941" from-port="0" to-layer="947" to-port="0" />
		<edge from-layer="942" from-port="0" to-layer="944" to-port="0" />
		<edge from-layer="943" from-port="0" to-layer="944" to-port="1" />
		<edge from-layer="944" from-port="2" to-layer="949" to-port="1" />
		<edge from-layer="944" from-port="2" to-layer="946" to-port="0" />
		<edge from-layer="945" from-port="0" to-layer="946" to-port="1" />
		<edge from-layer="946" from-port="2" to-layer="947" to-port="1" />
		<edge from-layer="947" from-port="2" to-layer="949" to-port="0" />
		<edge from-layer="948" from-port="0" to-layer="949" to-port="2" />
		<edge from-layer="949" from-port="3" to-layer="950" to-port="1" />
		<edge from-layer="950" from-port="2" to-layer="951" to-port="1" />
		<edge from-layer="951" from-port="2" to-layer="953" to-port="0" />
		<edge from-layer="952" from-port="0" to-layer="953" to-port="1" />
		<edge from-layer="953" from-port="2" to-layer="962" to-port="0" />
		<edge from-layer="954" from-port="0" to-layer="957" to-port="0" />
		<edge from-layer="955" from-port="0" to-layer="956" to-port="1" />
		<edge from-layer="956" from-port="2" to-layer="957" to-port="1" />
		<edge from-layer="957" from-port="2" to-layer="959" to-port="0" />
		<edge from-layer="958" from-port="0" to-layer="959" to-port="1" />
		<edge from-layer="959" from-port="2" to-layer="961" to-port="0" />
		<edge from-layer="960" from-port="0" to-layer="961" to-port="1" />
		<edge from-layer="961" from-port="2" to-layer="962" to-port="1" />
		<edge from-layer="962" from-port="2" to-layer="964" to-port="0" />
		<edge from-layer="962" from-port="2" to-layer="983" to-port="0" />
		<edge from-layer="963" from-port="0" to-layer="964" to-port="2" />
		<edge from-layer="964" from-port="3" to-layer="966" to-port="0" />
		<edge from-layer="965" from-port="0" to-layer="966" to-port="1" />
		<edge from-layer="966" from-port="2" to-layer="968" to-port="0" />
		<edge from-layer="967" from-port="0" to-layer="968" to-port="1" />
		<edge from-layer="968" from-port="2" to-layer="1015" to-port="0" />
		<edge from-layer="968" from-port="2" to-layer="1017" to-port="0" />
		<edge from-layer="968" from-port="2" to-layer="969" to-port="1" />
		<edge from-layer="969" from-port="2" to-layer="971" to-port="0" />
		<edge from-layer="970" from-port="0" to-layer="971" to-port="1" />
		<edge from-layer="971" from-port="2" to-layer="977" to-port="0" />
		<edge from-layer="972" from-port="0" to-layer="974" to-port="0" />
		<edge from-layer="973" from-port="0" to-layer="974" to-port="1" />
		<edge from-layer="974" from-port="2" to-layer="976" to-port="0" />
		<edge from-layer="975" from-port="0" to-layer="976" to-port="1" />
		<edge from-layer="976" from-port="2" to-layer="977" to-port="1" />
		<edge from-layer="977" from-port="2" to-layer="979" to-port="0" />
		<edge from-layer="978" from-port="0" to-layer="979" to-port="1" />
		<edge from-layer="979" from-port="2" to-layer="981" to-port="0" />
		<edge from-layer="980" from-port="0" to-layer="981" to-port="1" />
		<edge from-layer="981" from-port="2" to-layer="990" to-port="0" />
		<edge from-layer="982" from-port="0" to-layer="983" to-port="2" />
		<edge from-layer="983" from-port="3" to-layer="985" to-port="0" />
		<edge from-layer="984" from-port="0" to-layer="985" to-port="1" />
		<edge from-layer="985" from-port="2" to-layer="987" to-port="0" />
		<edge from-layer="986" from-port="0" to-layer="987" to-port="1" />
		<edge from-layer="987" from-port="2" to-layer="989" to-port="0" />
		<edge from-layer="988" from-port="0" to-layer="989" to-port="1" />
		<edge from-layer="989" from-port="2" to-layer="990" to-port="1" />
		<edge from-layer="990" from-port="2" to-layer="992" to-port="0" />
		<edge from-layer="991" from-port="0" to-layer="992" to-port="1" />
		<edge from-layer="992" from-port="2" to-layer="994" to-port="0" />
		<edge from-layer="993" from-port="0" to-layer="994" to-port="1" />
		<edge from-layer="994" from-port="2" to-layer="995" to-port="1" />
		<edge from-layer="995" from-port="2" to-layer="1025" to-port="0" />
		<edge from-layer="996" from-port="0" to-layer="999" to-port="0" />
		<edge from-layer="997" from-port="0" to-layer="998" to-port="1" />
		<edge from-layer="998" from-port="2" to-layer="999" to-port="1" />
		<edge from-layer="999" from-port="2" to-layer="1001" to-port="0" />
		<edge from-layer="1000" from-port="0" to-layer="1001" to-port="1" />
		<edge from-layer="1001" from-port="2" to-layer="1002" to-port="0" />
		<edge from-layer="1002" from-port="1" to-layer="1013" to-port="0" />
		<edge from-layer="1003" from-port="2" to-layer="1004" to-port="0" />
		<edge from-layer="1004" from-port="1" to-layer="1010" to-port="0" />
		<edge from-layer="1004" from-port="1" to-layer="1007" to-port="0" />
		<edge from-layer="1005" from-port="0" to-layer="1009" to-port="0" />
		<edge from-layer="1006" from-port="0" to-layer="1008" to-port="0" />
		<edge from-layer="1007" from-port="2" to-layer="1008" to-port="1" />
		<edge from-layer="1007" from-port="2" to-layer="1045" to-port="0" />
		<edge from-layer="1008" from-port="2" to-layer="1009" to-port="1" />
		<edge from-layer="1009" from-port="2" to-layer="1010" to-port="1" />
		<edge from-layer="1010" from-port="2" to-layer="1012" to-port="0" />
		<edge from-layer="1011" from-port="0" to-layer="1012" to-port="1" />
		<edge from-layer="1012" from-port="2" to-layer="1013" to-port="1" />
		<edge from-layer="1013" from-port="2" to-layer="1020" to-port="0" />
		<edge from-layer="1014" from-port="0" to-layer="1015" to-port="1" />
		<edge from-layer="1015" from-port="2" to-layer="1018" to-port="0" />
		<edge from-layer="1016" from-port="0" to-layer="1017" to-port="1" />
		<edge from-layer="1017" from-port="2" to-layer="1018" to-port="1" />
		<edge from-layer="1018" from-port="2" to-layer="1019" to-port="0" />
		<edge from-layer="1019" from-port="1" to-layer="1020" to-port="1" />
		<edge from-layer="1020" from-port="2" to-layer="1022" to-port="0" />
		<edge from-layer="1021" from-port="0" to-layer="1022" to-port="1" />
		<edge from-layer="1022" from-port="2" to-layer="1024" to-port="0" />
		<edge from-layer="1023" from-port="0" to-layer="1024" to-port="1" />
		<edge from-layer="1024" from-port="2" to-layer="1025" to-port="1" />
		<edge from-layer="1025" from-port="2" to-layer="1026" to-port="0" />
		<edge from-layer="1026" from-port="2" to-layer="1028" to-port="0" />
		<edge from-layer="1027" from-port="0" to-layer="1028" to-port="1" />
		<edge from-layer="1028" from-port="2" to-layer="1030" to-port="0" />
		<edge from-layer="1029" from-port="0" to-layer="1030" to-port="1" />
		<edge from-layer="1030" from-port="2" to-layer="1032" to-port="0" />
		<edge from-layer="1031" from-port="0" to-layer="1032" to-port="1" />
		<edge from-layer="1032" from-port="2" to-layer="1037" to-port="0" />
		<edge from-layer="1033" from-port="0" to-layer="1037" to-port="1" />
		<edge from-layer="1034" from-port="0" to-layer="1037" to-port="2" />
		<edge from-layer="1035" from-port="0" to-layer="1037" to-port="3" />
		<edge from-layer="1036" from-port="0" to-layer="1037" to-port="4" />
		<edge from-layer="1037" from-port="5" to-layer="1042" to-port="0" />
		<edge from-layer="1038" from-port="0" to-layer="1039" to-port="0" />
		<edge from-layer="1039" from-port="1" to-layer="1041" to-port="0" />
		<edge from-layer="1040" from-port="0" to-layer="1041" to-port="1" />
		<edge from-layer="1041" from-port="2" to-layer="1042" to-port="1" />
		<edge from-layer="1042" from-port="2" to-layer="1043" to-port="1" />
		<edge from-layer="1043" from-port="2" to-layer="1049" to-port="0" />
		<edge from-layer="1044" from-port="0" to-layer="1045" to-port="1" />
		<edge from-layer="1045" from-port="2" to-layer="1047" to-port="0" />
		<edge from-layer="1046" from-port="0" to-layer="1047" to-port="1" />
		<edge from-layer="1047" from-port="2" to-layer="1048" to-port="0" />
		<edge from-layer="1048" from-port="1" to-layer="1049" to-port="1" />
		<edge from-layer="1049" from-port="2" to-layer="1050" to-port="1" />
		<edge from-layer="1050" from-port="2" to-layer="1055" to-port="0" />
		<edge from-layer="1051" from-port="0" to-layer="1054" to-port="0" />
		<edge from-layer="1052" from-port="0" to-layer="1054" to-port="1" />
		<edge from-layer="1053" from-port="0" to-layer="1054" to-port="2" />
		<edge from-layer="1054" from-port="3" to-layer="1055" to-port="1" />
		<edge from-layer="1055" from-port="2" to-layer="1057" to-port="0" />
		<edge from-layer="1056" from-port="0" to-layer="1057" to-port="1" />
		<edge from-layer="1057" from-port="2" to-layer="1059" to-port="0" />
		<edge from-layer="1058" from-port="0" to-layer="1059" to-port="1" />
		<edge from-layer="1059" from-port="2" to-layer="1066" to-port="0" />
		<edge from-layer="1059" from-port="2" to-layer="1085" to-port="0" />
		<edge from-layer="1060" from-port="0" to-layer="1084" to-port="0" />
		<edge from-layer="1061" from-port="0" to-layer="1072" to-port="0" />
		<edge from-layer="1062" from-port="0" to-layer="1066" to-port="1" />
		<edge from-layer="1063" from-port="0" to-layer="1066" to-port="2" />
		<edge from-layer="1064" from-port="0" to-layer="1066" to-port="3" />
		<edge from-layer="1065" from-port="0" to-layer="1066" to-port="4" />
		<edge from-layer="1066" from-port="5" to-layer="1071" to-port="0" />
		<edge from-layer="1067" from-port="0" to-layer="1068" to-port="0" />
		<edge from-layer="1068" from-port="1" to-layer="1070" to-port="0" />
		<edge from-layer="1069" from-port="0" to-layer="1070" to-port="1" />
		<edge from-layer="1070" from-port="2" to-layer="1071" to-port="1" />
		<edge from-layer="1071" from-port="2" to-layer="1072" to-port="1" />
		<edge from-layer="1072" from-port="2" to-layer="1073" to-port="0" />
		<edge from-layer="1073" from-port="1" to-layer="1078" to-port="0" />
		<edge from-layer="1074" from-port="0" to-layer="1078" to-port="1" />
		<edge from-layer="1075" from-port="0" to-layer="1078" to-port="2" />
		<edge from-layer="1076" from-port="0" to-layer="1078" to-port="3" />
		<edge from-layer="1077" from-port="0" to-layer="1078" to-port="4" />
		<edge from-layer="1078" from-port="5" to-layer="1083" to-port="0" />
		<edge from-layer="1079" from-port="0" to-layer="1080" to-port="0" />
		<edge from-layer="1080" from-port="1" to-layer="1082" to-port="0" />
		<edge from-layer="1081" from-port="0" to-layer="1082" to-port="1" />
		<edge from-layer="1082" from-port="2" to-layer="1083" to-port="1" />
		<edge from-layer="1083" from-port="2" to-layer="1084" to-port="1" />
		<edge from-layer="1084" from-port="2" to-layer="1085" to-port="1" />
		<edge from-layer="1085" from-port="2" to-layer="1090" to-port="0" />
		<edge from-layer="1086" from-port="0" to-layer="1089" to-port="0" />
		<edge from-layer="1087" from-port="0" to-layer="1089" to-port="1" />
		<edge from-layer="1088" from-port="0" to-layer="1089" to-port="2" />
		<edge from-layer="1089" from-port="3" to-layer="1090" to-port="1" />
		<edge from-layer="1090" from-port="2" to-layer="1092" to-port="0" />
		<edge from-layer="1091" from-port="0" to-layer="1092" to-port="1" />
		<edge from-layer="1092" from-port="2" to-layer="1094" to-port="0" />
		<edge from-layer="1093" from-port="0" to-layer="1094" to-port="1" />
		<edge from-layer="1094" from-port="2" to-layer="1096" to-port="0" />
		<edge from-layer="1095" from-port="0" to-layer="1096" to-port="1" />
		<edge from-layer="1096" from-port="2" to-layer="1098" to-port="0" />
		<edge from-layer="1097" from-port="0" to-layer="1098" to-port="1" />
		<edge from-layer="1098" from-port="2" to-layer="1103" to-port="0" />
		<edge from-layer="1098" from-port="2" to-layer="1181" to-port="0" />
		<edge from-layer="1099" from-port="0" to-layer="1103" to-port="1" />
		<edge from-layer="1100" from-port="0" to-layer="1103" to-port="2" />
		<edge from-layer="1101" from-port="0" to-layer="1103" to-port="3" />
		<edge from-layer="1102" from-port="0" to-layer="1103" to-port="4" />
		<edge from-layer="1103" from-port="5" to-layer="1108" to-port="0" />
		<edge from-layer="1104" from-port="0" to-layer="1105" to-port="0" />
		<edge from-layer="1105" from-port="1" to-layer="1107" to-port="0" />
		<edge from-layer="1106" from-port="0" to-layer="1107" to-port="1" />
		<edge from-layer="1107" from-port="2" to-layer="1108" to-port="1" />
		<edge from-layer="1108" from-port="2" to-layer="1110" to-port="0" />
		<edge from-layer="1108" from-port="2" to-layer="1133" to-port="0" />
		<edge from-layer="1109" from-port="0" to-layer="1110" to-port="1" />
		<edge from-layer="1110" from-port="2" to-layer="1112" to-port="0" />
		<edge from-layer="1111" from-port="0" to-layer="1112" to-port="1" />
		<edge from-layer="1112" from-port="2" to-layer="1116" to-port="0" />
		<edge from-layer="1112" from-port="2" to-layer="1123" to-port="0" />
		<edge from-layer="1113" from-port="0" to-layer="1115" to-port="0" />
		<edge from-layer="1113" from-port="0" to-layer="1122" to-port="0" />
		<edge from-layer="1114" from-port="0" to-layer="1120" to-port="0" />
		<edge from-layer="1114" from-port="0" to-layer="1121" to-port="0" />
		<edge from-layer="1115" from-port="1" to-layer="1121" to-port="1" />
		<edge from-layer="1116" from-port="1" to-layer="1117" to-port="0" />
		<edge from-layer="1117" from-port="1" to-layer="1128" to-port="0" />
		<edge from-layer="1117" from-port="1" to-layer="1119" to-port="0" />
		<edge from-layer="1118" from-port="0" to-layer="1119" to-port="1" />
		<edge from-layer="1119" from-port="2" to-layer="1120" to-port="1" />
		<edge from-layer="1120" from-port="2" to-layer="1121" to-port="2" />
		<edge from-layer="1121" from-port="3" to-layer="1122" to-port="1" />
		<edge from-layer="1122" from-port="2" to-layer="1123" to-port="1" />
		<edge from-layer="1123" from-port="2" to-layer="1132" to-port="0" />
		<edge from-layer="1124" from-port="0" to-layer="1131" to-port="0" />
		<edge from-layer="1124" from-port="0" to-layer="1126" to-port="0" />
		<edge from-layer="1125" from-port="0" to-layer="1129" to-port="0" />
		<edge from-layer="1125" from-port="0" to-layer="1130" to-port="0" />
		<edge from-layer="1126" from-port="1" to-layer="1130" to-port="1" />
		<edge from-layer="1127" from-port="0" to-layer="1128" to-port="1" />
		<edge from-layer="1128" from-port="2" to-layer="1129" to-port="1" />
		<edge from-layer="1129" from-port="2" to-layer="1130" to-port="2" />
		<edge from-layer="1130" from-port="3" to-layer="1131" to-port="1" />
		<edge from-layer="1131" from-port="2" to-layer="1132" to-port="1" />
		<edge from-layer="1132" from-port="2" to-layer="1134" to-port="0" />
		<edge from-layer="1133" from-port="1" to-layer="1134" to-port="1" />
		<edge from-layer="1134" from-port="2" to-layer="1136" to-port="0" />
		<edge from-layer="1135" from-port="0" to-layer="1136" to-port="1" />
		<edge from-layer="1136" from-port="2" to-layer="1138" to-port="0" />
		<edge from-layer="1137" from-port="0" to-layer="1138" to-port="1" />
		<edge from-layer="1138" from-port="2" to-layer="1139" to-port="0" />
		<edge from-layer="1139" from-port="1" to-layer="1144" to-port="0" />
		<edge from-layer="1140" from-port="0" to-layer="1144" to-port="1" />
		<edge from-layer="1141" from-port="0" to-layer="1144" to-port="2" />
		<edge from-layer="1142" from-port="0" to-layer="1144" to-port="3" />
		<edge from-layer="1143" from-port="0" to-layer="1144" to-port="4" />
		<edge from-layer="1144" from-port="5" to-layer="1149" to-port="0" />
		<edge from-layer="1145" from-port="0" to-layer="1146" to-port="0" />
		<edge from-layer="1146" from-port="1" to-layer="1148" to-port="0" />
		<edge from-layer="1147" from-port="0" to-layer="1148" to-port="1" />
		<edge from-layer="1148" from-port="2" to-layer="1149" to-port="1" />
		<edge from-layer="1149" from-port="2" to-layer="1151" to-port="0" />
		<edge from-layer="1149" from-port="2" to-layer="1174" to-port="0" />
		<edge from-layer="1150" from-port="0" to-layer="1151" to-port="1" />
		<edge from-layer="1151" from-port="2" to-layer="1153" to-port="0" />
		<edge from-layer="1152" from-port="0" to-layer="1153" to-port="1" />
		<edge from-layer="1153" from-port="2" to-layer="1157" to-port="0" />
		<edge from-layer="1153" from-port="2" to-layer="1164" to-port="0" />
		<edge from-layer="1154" from-port="0" to-layer="1156" to-port="0" />
		<edge from-layer="1154" from-port="0" to-layer="1163" to-port="0" />
		<edge from-layer="1155" from-port="0" to-layer="1161" to-port="0" />
		<edge from-layer="1155" from-port="0" to-layer="1162" to-port="0" />
		<edge from-layer="1156" from-port="1" to-layer="1162" to-port="1" />
		<edge from-layer="1157" from-port="1" to-layer="1158" to-port="0" />
		<edge from-layer="1158" from-port="1" to-layer="1169" to-port="0" />
		<edge from-layer="1158" from-port="1" to-layer="1160" to-port="0" />
		<edge from-layer="1159" from-port="0" to-layer="1160" to-port="1" />
		<edge from-layer="1160" from-port="2" to-layer="1161" to-port="1" />
		<edge from-layer="1161" from-port="2" to-layer="1162" to-port="2" />
		<edge from-layer="1162" from-port="3" to-layer="1163" to-port="1" />
		<edge from-layer="1163" from-port="2" to-layer="1164" to-port="1" />
		<edge from-layer="1164" from-port="2" to-layer="1173" to-port="0" />
		<edge from-layer="1165" from-port="0" to-layer="1172" to-port="0" />
		<edge from-layer="1165" from-port="0" to-layer="1167" to-port="0" />
		<edge from-layer="1166" from-port="0" to-layer="1170" to-port="0" />
		<edge from-layer="1166" from-port="0" to-layer="1171" to-port="0" />
		<edge from-layer="1167" from-port="1" to-layer="1171" to-port="1" />
		<edge from-layer="1168" from-port="0" to-layer="1169" to-port="1" />
		<edge from-layer="1169" from-port="2" to-layer="1170" to-port="1" />
		<edge from-layer="1170" from-port="2" to-layer="1171" to-port="2" />
		<edge from-layer="1171" from-port="3" to-layer="1172" to-port="1" />
		<edge from-layer="1172" from-port="2" to-layer="1173" to-port="1" />
		<edge from-layer="1173" from-port="2" to-layer="1175" to-port="0" />
		<edge from-layer="1174" from-port="1" to-layer="1175" to-port="1" />
		<edge from-layer="1175" from-port="2" to-layer="1177" to-port="0" />
		<edge from-layer="1176" from-port="0" to-layer="1177" to-port="1" />
		<edge from-layer="1177" from-port="2" to-layer="1179" to-port="0" />
		<edge from-layer="1178" from-port="0" to-layer="1179" to-port="1" />
		<edge from-layer="1179" from-port="2" to-layer="1180" to-port="0" />
		<edge from-layer="1180" from-port="1" to-layer="1181" to-port="1" />
		<edge from-layer="1181" from-port="2" to-layer="1182" to-port="0" />
		<edge from-layer="1181" from-port="2" to-layer="1192" to-port="0" />
		<edge from-layer="1182" from-port="1" to-layer="1189" to-port="0" />
		<edge from-layer="1183" from-port="0" to-layer="1186" to-port="0" />
		<edge from-layer="1183" from-port="0" to-layer="1189" to-port="1" />
		<edge from-layer="1184" from-port="0" to-layer="1189" to-port="2" />
		<edge from-layer="1185" from-port="0" to-layer="1187" to-port="0" />
		<edge from-layer="1186" from-port="1" to-layer="1187" to-port="1" />
		<edge from-layer="1187" from-port="2" to-layer="1189" to-port="3" />
		<edge from-layer="1188" from-port="0" to-layer="1189" to-port="4" />
		<edge from-layer="1189" from-port="5" to-layer="1191" to-port="0" />
		<edge from-layer="1190" from-port="0" to-layer="1191" to-port="1" />
		<edge from-layer="1191" from-port="2" to-layer="1192" to-port="1" />
		<edge from-layer="1192" from-port="2" to-layer="1194" to-port="0" />
		<edge from-layer="1193" from-port="0" to-layer="1194" to-port="1" />
		<edge from-layer="1194" from-port="2" to-layer="1195" to-port="1" />
		<edge from-layer="1195" from-port="2" to-layer="1200" to-port="0" />
		<edge from-layer="1196" from-port="0" to-layer="1200" to-port="1" />
		<edge from-layer="1197" from-port="0" to-layer="1200" to-port="2" />
		<edge from-layer="1198" from-port="0" to-layer="1200" to-port="3" />
		<edge from-layer="1199" from-port="0" to-layer="1200" to-port="4" />
		<edge from-layer="1200" from-port="5" to-layer="1205" to-port="0" />
		<edge from-layer="1201" from-port="0" to-layer="1202" to-port="0" />
		<edge from-layer="1202" from-port="1" to-layer="1204" to-port="0" />
		<edge from-layer="1203" from-port="0" to-layer="1204" to-port="1" />
		<edge from-layer="1204" from-port="2" to-layer="1205" to-port="1" />
		<edge from-layer="1205" from-port="2" to-layer="1207" to-port="0" />
		<edge from-layer="1205" from-port="2" to-layer="1230" to-port="0" />
		<edge from-layer="1206" from-port="0" to-layer="1207" to-port="1" />
		<edge from-layer="1207" from-port="2" to-layer="1209" to-port="0" />
		<edge from-layer="1208" from-port="0" to-layer="1209" to-port="1" />
		<edge from-layer="1209" from-port="2" to-layer="1213" to-port="0" />
		<edge from-layer="1209" from-port="2" to-layer="1220" to-port="0" />
		<edge from-layer="1210" from-port="0" to-layer="1219" to-port="0" />
		<edge from-layer="1210" from-port="0" to-layer="1212" to-port="0" />
		<edge from-layer="1211" from-port="0" to-layer="1217" to-port="0" />
		<edge from-layer="1211" from-port="0" to-layer="1218" to-port="0" />
		<edge from-layer="1212" from-port="1" to-layer="1218" to-port="1" />
		<edge from-layer="1213" from-port="1" to-layer="1214" to-port="0" />
		<edge from-layer="1214" from-port="1" to-layer="1225" to-port="0" />
		<edge from-layer="1214" from-port="1" to-layer="1216" to-port="0" />
		<edge from-layer="1215" from-port="0" to-layer="1216" to-port="1" />
		<edge from-layer="1216" from-port="2" to-layer="1217" to-port="1" />
		<edge from-layer="1217" from-port="2" to-layer="1218" to-port="2" />
		<edge from-layer="1218" from-port="3" to-layer="1219" to-port="1" />
		<edge from-layer="1219" from-port="2" to-layer="1220" to-port="1" />
		<edge from-layer="1220" from-port="2" to-layer="1229" to-port="0" />
		<edge from-layer="1221" from-port="0" to-layer="1223" to-port="0" />
		<edge from-layer="1221" from-port="0" to-layer="1228" to-port="0" />
		<edge from-layer="1222" from-port="0" to-layer="1226" to-port="0" />
		<edge from-layer="1222" from-port="0" to-layer="1227" to-port="0" />
		<edge from-layer="1223" from-port="1" to-layer="1227" to-port="1" />
		<edge from-layer="1224" from-port="0" to-layer="1225" to-port="1" />
		<edge from-layer="1225" from-port="2" to-layer="1226" to-port="1" />
		<edge from-layer="1226" from-port="2" to-layer="1227" to-port="2" />
		<edge from-layer="1227" from-port="3" to-layer="1228" to-port="1" />
		<edge from-layer="1228" from-port="2" to-layer="1229" to-port="1" />
		<edge from-layer="1229" from-port="2" to-layer="1231" to-port="0" />
		<edge from-layer="1230" from-port="1" to-layer="1231" to-port="1" />
		<edge from-layer="1231" from-port="2" to-layer="1233" to-port="0" />
		<edge from-layer="1232" from-port="0" to-layer="1233" to-port="1" />
		<edge from-layer="1233" from-port="2" to-layer="1235" to-port="0" />
		<edge from-layer="1234" from-port="0" to-layer="1235" to-port="1" />
		<edge from-layer="1235" from-port="2" to-layer="1236" to-port="0" />
		<edge from-layer="1236" from-port="1" to-layer="1241" to-port="0" />
		<edge from-layer="1237" from-port="0" to-layer="1241" to-port="1" />
		<edge from-layer="1238" from-port="0" to-layer="1241" to-port="2" />
		<edge from-layer="1239" from-port="0" to-layer="1241" to-port="3" />
		<edge from-layer="1240" from-port="0" to-layer="1241" to-port="4" />
		<edge from-layer="1241" from-port="5" to-layer="1246" to-port="0" />
		<edge from-layer="1242" from-port="0" to-layer="1243" to-port="0" />
		<edge from-layer="1243" from-port="1" to-layer="1245" to-port="0" />
		<edge from-layer="1244" from-port="0" to-layer="1245" to-port="1" />
		<edge from-layer="1245" from-port="2" to-layer="1246" to-port="1" />
		<edge from-layer="1246" from-port="2" to-layer="1248" to-port="0" />
		<edge from-layer="1246" from-port="2" to-layer="1271" to-port="0" />
		<edge from-layer="1247" from-port="0" to-layer="1248" to-port="1" />
		<edge from-layer="1248" from-port="2" to-layer="1250" to-port="0" />
		<edge from-layer="1249" from-port="0" to-layer="1250" to-port="1" />
		<edge from-layer="1250" from-port="2" to-layer="1254" to-port="0" />
		<edge from-layer="1250" from-port="2" to-layer="1261" to-port="0" />
		<edge from-layer="1251" from-port="0" to-layer="1260" to-port="0" />
		<edge from-layer="1251" from-port="0" to-layer="1253" to-port="0" />
		<edge from-layer="1252" from-port="0" to-layer="1258" to-port="0" />
		<edge from-layer="1252" from-port="0" to-layer="1259" to-port="0" />
		<edge from-layer="1253" from-port="1" to-layer="1259" to-port="1" />
		<edge from-layer="1254" from-port="1" to-layer="1255" to-port="0" />
		<edge from-layer="1255" from-port="1" to-layer="1257" to-port="0" />
		<edge from-layer="1255" from-port="1" to-layer="1266" to-port="0" />
		<edge from-layer="1256" from-port="0" to-layer="1257" to-port="1" />
		<edge from-layer="1257" from-port="2" to-layer="1258" to-port="1" />
		<edge from-layer="1258" from-port="2" to-layer="1259" to-port="2" />
		<edge from-layer="1259" from-port="3" to-layer="1260" to-port="1" />
		<edge from-layer="1260" from-port="2" to-layer="1261" to-port="1" />
		<edge from-layer="1261" from-port="2" to-layer="1270" to-port="0" />
		<edge from-layer="1262" from-port="0" to-layer="1264" to-port="0" />
		<edge from-layer="1262" from-port="0" to-layer="1269" to-port="0" />
		<edge from-layer="1263" from-port="0" to-layer="1267" to-port="0" />
		<edge from-layer="1263" from-port="0" to-layer="1268" to-port="0" />
		<edge from-layer="1264" from-port="1" to-layer="1268" to-port="1" />
		<edge from-layer="1265" from-port="0" to-layer="1266" to-port="1" />
		<edge from-layer="1266" from-port="2" to-layer="1267" to-port="1" />
		<edge from-layer="1267" from-port="2" to-layer="1268" to-port="2" />
		<edge from-layer="1268" from-port="3" to-layer="1269" to-port="1" />
		<edge from-layer="1269" from-port="2" to-layer="1270" to-port="1" />
		<edge from-layer="1270" from-port="2" to-layer="1272" to-port="0" />
		<edge from-layer="1271" from-port="1" to-layer="1272" to-port="1" />
		<edge from-layer="1272" from-port="2" to-layer="1274" to-port="0" />
		<edge from-layer="1273" from-port="0" to-layer="1274" to-port="1" />
		<edge from-layer="1274" from-port="2" to-layer="1276" to-port="0" />
		<edge from-layer="1275" from-port="0" to-layer="1276" to-port="1" />
		<edge from-layer="1276" from-port="2" to-layer="1277" to-port="0" />
		<edge from-layer="1277" from-port="1" to-layer="1282" to-port="0" />
		<edge from-layer="1278" from-port="0" to-layer="1282" to-port="1" />
		<edge from-layer="1279" from-port="0" to-layer="1282" to-port="2" />
		<edge from-layer="1280" from-port="0" to-layer="1282" to-port="3" />
		<edge from-layer="1281" from-port="0" to-layer="1282" to-port="4" />
		<edge from-layer="1282" from-port="5" to-layer="1287" to-port="0" />
		<edge from-layer="1283" from-port="0" to-layer="1284" to-port="0" />
		<edge from-layer="1284" from-port="1" to-layer="1286" to-port="0" />
		<edge from-layer="1285" from-port="0" to-layer="1286" to-port="1" />
		<edge from-layer="1286" from-port="2" to-layer="1287" to-port="1" />
		<edge from-layer="1287" from-port="2" to-layer="1289" to-port="0" />
		<edge from-layer="1287" from-port="2" to-layer="1312" to-port="0" />
		<edge from-layer="1288" from-port="0" to-layer="1289" to-port="1" />
		<edge from-layer="1289" from-port="2" to-layer="1291" to-port="0" />
		<edge from-layer="1290" from-port="0" to-layer="1291" to-port="1" />
		<edge from-layer="1291" from-port="2" to-layer="1295" to-port="0" />
		<edge from-layer="1291" from-port="2" to-layer="1302" to-port="0" />
		<edge from-layer="1292" from-port="0" to-layer="1294" to-port="0" />
		<edge from-layer="1292" from-port="0" to-layer="1301" to-port="0" />
		<edge from-layer="1293" from-port="0" to-layer="1299" to-port="0" />
		<edge from-layer="1293" from-port="0" to-layer="1300" to-port="0" />
		<edge from-layer="1294" from-port="1" to-layer="1300" to-port="1" />
		<edge from-layer="1295" from-port="1" to-layer="1296" to-port="0" />
		<edge from-layer="1296" from-port="1" to-layer="1298" to-port="0" />
		<edge from-layer="1296" from-port="1" to-layer="1307" to-port="0" />
		<edge from-layer="1297" from-port="0" to-layer="1298" to-port="1" />
		<edge from-layer="1298" from-port="2" to-layer="1299" to-port="1" />
		<edge from-layer="1299" from-port="2" to-layer="1300" to-port="2" />
		<edge from-layer="1300" from-port="3" to-layer="1301" to-port="1" />
		<edge from-layer="1301" from-port="2" to-layer="1302" to-port="1" />
		<edge from-layer="1302" from-port="2" to-layer="1311" to-port="0" />
		<edge from-layer="1303" from-port="0" to-layer="1305" to-port="0" />
		<edge from-layer="1303" from-port="0" to-layer="1310" to-port="0" />
		<edge from-layer="1304" from-port="0" to-layer="1308" to-port="0" />
		<edge from-layer="1304" from-port="0" to-layer="1309" to-port="0" />
		<edge from-layer="1305" from-port="1" to-layer="1309" to-port="1" />
		<edge from-layer="1306" from-port="0" to-layer="1307" to-port="1" />
		<edge from-layer="1307" from-port="2" to-layer="1308" to-port="1" />
		<edge from-layer="1308" from-port="2" to-layer="1309" to-port="2" />
		<edge from-layer="1309" from-port="3" to-layer="1310" to-port="1" />
		<edge from-layer="1310" from-port="2" to-layer="1311" to-port="1" />
		<edge from-layer="1311" from-port="2" to-layer="1313" to-port="0" />
		<edge from-layer="1312" from-port="1" to-layer="1313" to-port="1" />
		<edge from-layer="1313" from-port="2" to-layer="1315" to-port="0" />
		<edge from-layer="1314" from-port="0" to-layer="1315" to-port="1" />
		<edge from-layer="1315" from-port="2" to-layer="1317" to-port="0" />
		<edge from-layer="1316" from-port="0" to-layer="1317" to-port="1" />
		<edge from-layer="1317" from-port="2" to-layer="1318" to-port="0" />
		<edge from-layer="1318" from-port="1" to-layer="1320" to-port="0" />
		<edge from-layer="1319" from-port="0" to-layer="1320" to-port="1" />
		<edge from-layer="1320" from-port="2" to-layer="1321" to-port="0" />
		<edge from-layer="1321" from-port="1" to-layer="1323" to-port="0" />
		<edge from-layer="1321" from-port="1" to-layer="1329" to-port="0" />
		<edge from-layer="1322" from-port="0" to-layer="1323" to-port="1" />
		<edge from-layer="1323" from-port="2" to-layer="1325" to-port="0" />
		<edge from-layer="1324" from-port="0" to-layer="1325" to-port="1" />
		<edge from-layer="1325" from-port="2" to-layer="1326" to-port="0" />
		<edge from-layer="1326" from-port="1" to-layer="1327" to-port="0" />
		<edge from-layer="1327" from-port="1" to-layer="1334" to-port="0" />
		<edge from-layer="1328" from-port="0" to-layer="1329" to-port="1" />
		<edge from-layer="1329" from-port="3" to-layer="1331" to-port="0" />
		<edge from-layer="1330" from-port="0" to-layer="1331" to-port="1" />
		<edge from-layer="1331" from-port="2" to-layer="1332" to-port="0" />
		<edge from-layer="1332" from-port="1" to-layer="1333" to-port="0" />
	</edges>
	<rt_info>
		<info name="OpenVINO Runtime" value="2026.5.0-23836-f36b4c17f38-releases/2026/5" />
		<framework>
			<m2occ.config value="{&quot;backbone_depth&quot;: 18, &quot;camera_names&quot;: [&quot;CAM_FRONT&quot;, &quot;CAM_FRONT_RIGHT&quot;, &quot;CAM_FRONT_LEFT&quot;, &quot;CAM_BACK&quot;, &quot;CAM_BACK_LEFT&quot;, &quot;CAM_BACK_RIGHT&quot;], &quot;encoder_layers&quot;: [1, 2], &quot;fmm&quot;: {&quot;ema_lambda&quot;: 0.1, &quot;num_prototypes&quot;: 3, &quot;temperature&quot;: 0.1}, &quot;fmm_at&quot;: &quot;encoder&quot;, &quot;fmm_mode&quot;: &quot;single&quot;, &quot;fpn_channels&quot;: 64, &quot;fpn_strides&quot;: [8, 16], &quot;image_height&quot;: 160, &quot;image_width&quot;: 288, &quot;mmr&quot;: {&quot;blocks&quot;: 3, &quot;dim&quot;: 96, &quot;heads&quot;: 4, &quot;layer_scale_init&quot;: 0.1, &quot;loss_weight&quot;: 1.0, &quot;mlp_ratio&quot;: 4.0, &quot;strip_skip&quot;: false}, &quot;name&quot;: &quot;small&quot;, &quot;num_heads&quot;: 4, &quot;num_points&quot;: [4, 4], &quot;out_dim&quot;: 24, &quot;pc_range&quot;: [-50.0, -50.0, -5.0, 50.0, 50.0, 3.0], &quot;use_fmm&quot;: false, &quot;use_mmr&quot;: false, &quot;volume_dims&quot;: [48, 96], &quot;volume_sizes&quot;: [[50, 50, 4], [25, 25, 2]]}" />
			<m2occ.stage value="decoder" />
		</framework>
		<nncf>
			<friendly_names_were_updated value="True" />
			<quantization>
				<advanced_parameters value="{}" />
				<fast_bias_correction value="True" />
				<ignored_scope>
					<names value="['/head/final_classifier/Conv', 'model.head.final_classifier.weight']" />
					<types value="['Add', 'Broadcast', 'Concat', 'Constant', 'Convert', 'Divide', 'Einsum', 'Equal', 'Gather', 'GatherElements', 'Greater', 'GreaterEqual', 'GridSample', 'Less', 'LessEqual', 'LogicalAnd', 'MVN', 'Maximum', 'Minimum', 'Multiply', 'Pad', 'Parameter', 'Range', 'ReduceMax', 'ReduceSum', 'Relu', 'Reshape', 'Result', 'Round', 'Select', 'ShapeOf', 'Slice', 'Softmax', 'Split', 'Squeeze', 'Subtract', 'TopK', 'Transpose', 'Unsqueeze']" />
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
