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
		<layer id="2" name="present" type="Parameter" version="opset1">
			<data shape="1,6" element_type="boolean" />
			<output>
				<port id="0" precision="BOOL" names="present">
					<dim>1</dim>
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="3" name="table" type="Parameter" version="opset1">
			<data shape="6,4" element_type="i64" />
			<output>
				<port id="0" precision="I64" names="table">
					<dim>6</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="4" name="targets" type="Parameter" version="opset1">
			<data shape="?" element_type="i64" />
			<output>
				<port id="0" precision="I64" names="targets">
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="5" name="/Constant_107" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_107_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="6" name="/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="7" name="/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_2_output_0" />
			</output>
		</layer>
		<layer id="8" name="Constant_13209" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="9" name="/Gather" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_output_0" />
			</output>
		</layer>
		<layer id="10" name="Constant_1124" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_1002">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="11" name="/Unsqueeze_23" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_23_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="12" name="/Concat_16" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Concat_16_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="13" name="/Reshape_26" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Reshape_26_output_0">
					<dim>1</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="14" name="/Constant_108" type="Const" version="opset1">
			<data element_type="i64" shape="6, 1" offset="16" size="48" />
			<output>
				<port id="0" precision="I64" names="/Constant_108_output_0">
					<dim>6</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="15" name="/Equal" type="Equal" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>6</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/Equal_output_0">
					<dim>6</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="16" name="/Cast_2" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="BOOL">
					<dim>6</dim>
					<dim>-1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Cast_2_output_0">
					<dim>6</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="17" name="Constant_1131" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::ReduceSum_1015">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="18" name="/ReduceSum" type="ReduceSum" version="opset1">
			<data keep_dims="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/ReduceSum_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="19" name="/Constant_109" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="64" size="40" />
			<output>
				<port id="0" precision="I64" names="/Constant_109_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="20" name="/Reshape_27" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Reshape_27_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="21" name="/Constant_110" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="104" size="4" />
			<output>
				<port id="0" precision="FP32" names="/Constant_110_output_0" />
			</output>
		</layer>
		<layer id="22" name="/Greater" type="Greater" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="BOOL" names="/Greater_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="23" name="/MatMul_1/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="104" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="24" name="/MatMul_1/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="25" name="/MatMul_1/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="104" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="26" name="/MatMul_1/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="27" name="/MatMul_1/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>6</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="28" name="mmr.out_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="64" offset="112" size="256" />
			<output>
				<port id="0" precision="FP32">
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="29" name="/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="1, 18" offset="368" size="144" />
			<output>
				<port id="0" precision="I64" names="/Constant_6_output_0">
					<dim>1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="30" name="/Constant_41" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="512" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_41_output_0" />
			</output>
		</layer>
		<layer id="31" name="Constant_13211" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="32" name="/Gather_1" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>6</dim>
					<dim>4</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
				</port>
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_1_output_0">
					<dim>-1</dim>
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="33" name="/Constant_20" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="520" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_20_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="34" name="/Constant_21" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_21_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="35" name="/Constant_22" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_22_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="36" name="/Constant_19" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_19_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="37" name="/Slice_3" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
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
				<port id="5" precision="I64" names="/Slice_3_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="38" name="/Sub_1" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Sub_1_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="39" name="/GreaterOrEqual" type="GreaterEqual" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/GreaterOrEqual_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="40" name="/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_1_output_0" />
			</output>
		</layer>
		<layer id="41" name="Constant_13299" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="42" name="/Gather_6" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="BOOL" names="/Gather_6_output_0">
					<dim>6</dim>
				</port>
			</output>
		</layer>
		<layer id="43" name="/Constant_12" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_12_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="44" name="/Constant_13" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_13_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="45" name="/Constant_14" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_14_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="46" name="/Constant_11" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_11_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="47" name="/Slice_1" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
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
				<port id="5" precision="I64" names="/Slice_1_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="48" name="/Constant_48" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_48_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="49" name="/Reshape_7" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Reshape_7_output_0">
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="50" name="Constant_13318" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="51" name="/Gather_8" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="BOOL">
					<dim>6</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
				</port>
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="BOOL" names="/Gather_8_output_0">
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="52" name="/Shape_1" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_1_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="53" name="/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_4_output_0" />
			</output>
		</layer>
		<layer id="54" name="Constant_13216" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="55" name="/Gather_2" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_2_output_0" />
			</output>
		</layer>
		<layer id="56" name="Constant_411" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_202">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="57" name="/Unsqueeze_5" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_5_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="58" name="/Constant_47" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_47_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="59" name="/Concat_5" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Concat_5_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="60" name="/Reshape_8" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/Reshape_8_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="61" name="/And_1" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/And_1_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="62" name="Constant_429" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_224">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="63" name="/Unsqueeze_7" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_7_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="64" name="/Constant_52" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="512" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_52_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="65" name="/Constant_53" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_53_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="66" name="/Constant_54" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_54_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="67" name="/Concat_7" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/Concat_7_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="68" name="/Reshape_10" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/Reshape_10_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="69" name="mmr.in_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="552" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="70" name="Constant_13218" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="71" name="/Gather_3" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/Gather_3_output_0">
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="72" name="Constant_13220" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="936" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="73" name="/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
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
				<port id="2" precision="FP32" names="/Transpose_output_0">
					<dim>6</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="74" name="/Constant_5" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="968" size="24" />
			<output>
				<port id="0" precision="I64" names="/Constant_5_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="75" name="/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Reshape_output_0">
					<dim>108</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="76" name="/Constant_40" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="512" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_40_output_0" />
			</output>
		</layer>
		<layer id="77" name="/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/Mul_1_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="78" name="/Constant_43" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="992" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_43_output_0" />
			</output>
		</layer>
		<layer id="79" name="/Constant_42" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_42_output_0" />
			</output>
		</layer>
		<layer id="80" name="/Sub_2" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Sub_2_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="81" name="Maximum_13290" type="Maximum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="82" name="/Clip_1" type="Minimum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Clip_1_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="83" name="/Add_1" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Add_1_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="84" name="/Constant_44" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_44_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="85" name="/Reshape_3" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Reshape_3_output_0">
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="86" name="Constant_13295" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="87" name="/Gather_5" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>108</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
				</port>
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/Gather_5_output_0">
					<dim>-1</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="88" name="Constant_370" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_151">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="89" name="/Unsqueeze_1" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="90" name="/Constant_31" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="512" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_31_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="91" name="/Constant_32" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1000" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_32_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="92" name="/Constant_33" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1008" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_33_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="93" name="/Concat_1" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/Concat_1_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="94" name="/Reshape_4" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Reshape_4_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="95" name="/Reshape_4/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1016" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="96" name="/Reshape_4/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1020" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="97" name="/Reshape_4/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1016" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="98" name="/Reshape_4/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="1020" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="99" name="/Reshape_4/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="100" name="Constant_102710" type="Const" version="opset1">
			<data element_type="i8" shape="64, 96" offset="1024" size="6144" />
			<output>
				<port id="0" precision="I8">
					<dim>64</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="101" name="Convert_102711" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>64</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>64</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="102" name="Constant_102712" type="Const" version="opset1">
			<data element_type="f32" shape="1, 96" offset="7168" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="103" name="/in_proj/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>64</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>64</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="104" name="/in_proj_1/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>64</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/in_proj_1/MatMul_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="105" name="/in_proj_1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/in_proj_1/Add_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="106" name="/Constant_16" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_16_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="107" name="/Constant_17" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="520" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_17_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="108" name="/Constant_18" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_18_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="109" name="/Constant_15" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_15_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="110" name="/Slice_2" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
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
				<port id="5" precision="I64" names="/Slice_2_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="111" name="/Less" type="Less" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/Less_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="112" name="/Constant_8" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_8_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="113" name="/Constant_9" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_9_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="114" name="/Constant_10" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_10_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="115" name="/Constant_7" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_7_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="116" name="/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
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
				<port id="5" precision="I64" names="/Slice_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="117" name="/Constant_45" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_45_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="118" name="/Reshape_5" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Reshape_5_output_0">
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="119" name="Constant_13303" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="120" name="/Gather_7" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="BOOL">
					<dim>6</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
				</port>
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="BOOL" names="/Gather_7_output_0">
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="121" name="Constant_407" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_197">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="122" name="/Unsqueeze_4" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="123" name="/Constant_46" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_46_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="124" name="/Concat_4" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Concat_4_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="125" name="/Reshape_6" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/Reshape_6_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="126" name="/And" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/And_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="127" name="Constant_423" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_215">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="128" name="/Unsqueeze_6" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_6_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="129" name="/Constant_49" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="512" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_49_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="130" name="/Constant_50" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_50_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="131" name="/Constant_51" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_51_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="132" name="/Concat_6" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/Concat_6_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="133" name="/Reshape_9" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/Reshape_9_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="134" name="mmr.in_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="7552" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="135" name="/Constant_23" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="512" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_23_output_0" />
			</output>
		</layer>
		<layer id="136" name="/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/Mul_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="137" name="/Constant_26" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="992" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_26_output_0" />
			</output>
		</layer>
		<layer id="138" name="/Constant_25" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_25_output_0" />
			</output>
		</layer>
		<layer id="139" name="/Constant_24" type="Const" version="opset1">
			<data element_type="i64" shape="1, 18" offset="7936" size="144" />
			<output>
				<port id="0" precision="I64" names="/Constant_24_output_0">
					<dim>1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="140" name="/Sub" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Sub_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="141" name="Maximum_13251" type="Maximum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="142" name="/Clip" type="Minimum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Clip_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="143" name="/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Add_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="144" name="/Constant_27" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_27_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="145" name="/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Reshape_1_output_0">
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="146" name="Constant_13256" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="147" name="/Gather_4" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>108</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
				</port>
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/Gather_4_output_0">
					<dim>-1</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="148" name="Constant_364" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_142">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="149" name="/Unsqueeze" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="150" name="/Constant_28" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="512" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_28_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="151" name="/Constant_29" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1000" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_29_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="152" name="/Constant_30" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1008" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_30_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="153" name="/Concat" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/Concat_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="154" name="/Reshape_2" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Reshape_2_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="155" name="/Reshape_2/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="8080" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="156" name="/Reshape_2/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="8084" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="157" name="/Reshape_2/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="8080" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="158" name="/Reshape_2/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="8084" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="159" name="/Reshape_2/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="160" name="/in_proj/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>64</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/in_proj/MatMul_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="161" name="/in_proj/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/in_proj/Add_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="162" name="onnx::Where_1131" type="Const" version="opset1">
			<data element_type="f32" shape="1, 1, 1, 96" offset="8088" size="384" />
			<output>
				<port id="0" precision="FP32" names="onnx::Where_1131">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="163" name="/Where" type="Select" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>96</dim>
				</port>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="FP32" names="/Where_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="164" name="/Where_1" type="Select" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>96</dim>
				</port>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="FP32" names="/Where_1_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="165" name="Constant_13506" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="8472" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="166" name="/Transpose_4" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Transpose_4_output_0">
					<dim>-1</dim>
					<dim>10</dim>
					<dim>18</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="167" name="/Shape_10" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>10</dim>
					<dim>18</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_10_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="168" name="/Constant_102" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_102_output_0" />
			</output>
		</layer>
		<layer id="169" name="Constant_13510" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="170" name="/Gather_22" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_22_output_0" />
			</output>
		</layer>
		<layer id="171" name="Constant_596" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_431">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="172" name="/Unsqueeze_18" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_18_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="173" name="/Shape_11" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>10</dim>
					<dim>18</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_11_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="174" name="/Constant_103" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_103_output_0" />
			</output>
		</layer>
		<layer id="175" name="Constant_13514" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="176" name="/Gather_23" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_23_output_0" />
			</output>
		</layer>
		<layer id="177" name="/Shape_12" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>10</dim>
					<dim>18</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_12_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="178" name="/Constant_104" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_104_output_0" />
			</output>
		</layer>
		<layer id="179" name="Constant_13518" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="180" name="/Gather_24" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_24_output_0" />
			</output>
		</layer>
		<layer id="181" name="/Mul_8" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/Mul_8_output_0" />
			</output>
		</layer>
		<layer id="182" name="Constant_598" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_433">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="183" name="/Unsqueeze_19" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_19_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="184" name="/Constant_105" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_105_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="185" name="/Concat_14" type="Concat" version="opset1">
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
				<port id="3" precision="I64" names="/Concat_14_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="186" name="/Reshape_24" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>10</dim>
					<dim>18</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Reshape_24_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="187" name="mmr.pos" type="Const" version="opset1">
			<data element_type="f32" shape="1, 180, 96" offset="8504" size="69120" />
			<output>
				<port id="0" precision="FP32" names="mmr.pos">
					<dim>1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="188" name="/Add_6" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Add_6_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="189" name="mmr.blocks.0.gamma1" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="77624" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.0.gamma1">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="190" name="mmr.blocks.0.attn.in_proj_bias" type="Const" version="opset1">
			<data element_type="f32" shape="288" offset="78008" size="1152" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.0.attn.in_proj_bias">
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="191" name="Constant_13534" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="192" name="Constant_13533" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="193" name="Constant_13532" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="194" name="Range_13535" type="Range" version="opset4">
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
		<layer id="195" name="MVN_13536" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="196" name="mmr.blocks.0.norm1.weight" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="79160" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.0.norm1.weight">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="197" name="Multiply_13544" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="198" name="mmr.blocks.0.norm1.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="79544" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.0.norm1.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="199" name="/blocks.0/norm1/LayerNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/norm1/LayerNormalization_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="200" name="Constant_13546" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="201" name="/blocks.0/attn/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Transpose_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="202" name="/blocks.0/attn/Transpose/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="79952" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="203" name="/blocks.0/attn/Transpose/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="79956" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="204" name="/blocks.0/attn/Transpose/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="79952" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="205" name="/blocks.0/attn/Transpose/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="79956" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="206" name="/blocks.0/attn/Transpose/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="207" name="Constant_102714" type="Const" version="opset1">
			<data element_type="i8" shape="96, 288" offset="79960" size="27648" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="208" name="Convert_102715" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="209" name="Constant_102716" type="Const" version="opset1">
			<data element_type="f32" shape="1, 288" offset="107608" size="1152" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="210" name="/blocks.0/attn/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>288</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="211" name="/blocks.0/attn/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/MatMul_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="212" name="/blocks.0/attn/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>288</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Add_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="213" name="/blocks.0/attn/Shape_4" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.0/attn/Shape_4_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="214" name="/blocks.0/attn/Constant_11" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_11_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="215" name="/blocks.0/attn/Constant_9" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_9_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="216" name="/blocks.0/attn/Constant_10" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="520" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_10_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="217" name="/blocks.0/attn/Mod" type="FloorMod" version="opset1">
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
				<port id="2" precision="I64" names="/blocks.0/attn/Mod_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="218" name="/blocks.0/attn/Constant_12" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_12_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="219" name="/blocks.0/attn/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Reshape_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="220" name="Constant_13592" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="221" name="ShapeOf_13593" type="ShapeOf" version="opset3">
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
		<layer id="222" name="Broadcast_13594" type="Broadcast" version="opset3">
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
		<layer id="223" name="Constant_13598" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="224" name="/blocks.0/attn/Slice_1" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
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
				<port id="5" precision="I64" names="/blocks.0/attn/Slice_1_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="225" name="/blocks.0/attn/Constant_8" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="520" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_8_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="226" name="/blocks.0/attn/Shape_3" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.0/attn/Shape_3_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="227" name="/blocks.0/attn/Constant_5" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_5_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="228" name="/blocks.0/attn/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108760" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_6_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="229" name="Constant_13568" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="230" name="ShapeOf_13569" type="ShapeOf" version="opset3">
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
		<layer id="231" name="Broadcast_13570" type="Broadcast" version="opset3">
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
		<layer id="232" name="/blocks.0/attn/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="233" name="/blocks.0/attn/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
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
				<port id="5" precision="I64" names="/blocks.0/attn/Slice_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="234" name="/blocks.0/attn/Constant_7" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_7_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="235" name="/blocks.0/attn/Squeeze" type="Squeeze" version="opset1">
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Squeeze_output_0" />
			</output>
		</layer>
		<layer id="236" name="Constant_629" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_467">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="237" name="/blocks.0/attn/Unsqueeze" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="238" name="/blocks.0/attn/Concat" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Concat_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="239" name="/blocks.0/attn/Constant_13" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_13_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="240" name="/blocks.0/attn/Add_1" type="Add" version="opset1">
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
				<port id="2" precision="I64" names="/blocks.0/attn/Add_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="241" name="/blocks.0/attn/Constant_14" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_14_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="242" name="/blocks.0/attn/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Reshape_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="243" name="/blocks.0/attn/Constant_15" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108760" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_15_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="244" name="Constant_13605" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="245" name="ShapeOf_13606" type="ShapeOf" version="opset3">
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
		<layer id="246" name="Broadcast_13607" type="Broadcast" version="opset3">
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
		<layer id="247" name="Constant_13611" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="248" name="/blocks.0/attn/Slice_2" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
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
				<port id="5" precision="I64" names="/blocks.0/attn/Slice_2_output_0">
					<dim>0</dim>
				</port>
			</output>
		</layer>
		<layer id="249" name="/blocks.0/attn/Concat_1" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
				<port id="2" precision="I64">
					<dim>0</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.0/attn/Concat_1_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="250" name="/blocks.0/attn/Reshape_2" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Reshape_2_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="251" name="/blocks.0/attn/Constant_16" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_16_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="252" name="/blocks.0/attn/Unsqueeze_1" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Unsqueeze_1_output_0">
					<dim>1</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="253" name="Constant_13617" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="108768" size="40" />
			<output>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="254" name="/blocks.0/attn/Transpose_1" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Transpose_1_output_0">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="255" name="/blocks.0/attn/Constant_17" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="520" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_17_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="256" name="/blocks.0/attn/Squeeze_1" type="Squeeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Squeeze_1_output_0">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="257" name="Constant_13621" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="258" name="/blocks.0/attn/Gather_3" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/blocks.0/attn/Gather_3_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="259" name="/blocks.0/attn/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.0/attn/Shape_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="260" name="/blocks.0/attn/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_output_0" />
			</output>
		</layer>
		<layer id="261" name="Constant_13550" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="262" name="/blocks.0/attn/Gather" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.0/attn/Gather_output_0" />
			</output>
		</layer>
		<layer id="263" name="Constant_658" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_498">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="264" name="/blocks.0/attn/Unsqueeze_2" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="265" name="/blocks.0/attn/Shape_1" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.0/attn/Shape_1_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="266" name="/blocks.0/attn/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_1_output_0" />
			</output>
		</layer>
		<layer id="267" name="Constant_13554" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="268" name="/blocks.0/attn/Gather_1" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.0/attn/Gather_1_output_0" />
			</output>
		</layer>
		<layer id="269" name="/blocks.0/attn/Constant_18" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_18_output_0" />
			</output>
		</layer>
		<layer id="270" name="/blocks.0/attn/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Mul_output_0" />
			</output>
		</layer>
		<layer id="271" name="Constant_660" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_500">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="272" name="/blocks.0/attn/Unsqueeze_3" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="273" name="/blocks.0/attn/Shape_2" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.0/attn/Shape_2_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="274" name="/blocks.0/attn/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_2_output_0" />
			</output>
		</layer>
		<layer id="275" name="Constant_13558" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="276" name="/blocks.0/attn/Gather_2" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.0/attn/Gather_2_output_0" />
			</output>
		</layer>
		<layer id="277" name="/blocks.0/attn/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_3_output_0" />
			</output>
		</layer>
		<layer id="278" name="/blocks.0/attn/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Div_output_0" />
			</output>
		</layer>
		<layer id="279" name="/blocks.0/attn/Cast" type="Convert" version="opset1">
			<data destination_type="i64" />
			<input>
				<port id="0" precision="I64" />
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.0/attn/Cast_output_0" />
			</output>
		</layer>
		<layer id="280" name="/blocks.0/attn/Cast_1" type="Convert" version="opset1">
			<data destination_type="i64" />
			<input>
				<port id="0" precision="I64" />
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.0/attn/Cast_1_output_0" />
			</output>
		</layer>
		<layer id="281" name="Constant_662" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_502">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="282" name="/blocks.0/attn/Unsqueeze_4" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="283" name="/blocks.0/attn/Concat_2" type="Concat" version="opset1">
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
				<port id="3" precision="I64" names="/blocks.0/attn/Concat_2_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="284" name="/blocks.0/attn/Reshape_3" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Reshape_3_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="285" name="Constant_13745" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="286" name="/blocks.0/attn/Transpose_2" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Transpose_2_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="287" name="Constant_686" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_530">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="288" name="/blocks.0/attn/Unsqueeze_9" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_9_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="289" name="/blocks.0/attn/Constant_22" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_22_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="290" name="Constant_689" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_534">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="291" name="/blocks.0/attn/Unsqueeze_10" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_10_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="292" name="Constant_691" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_536">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="293" name="/blocks.0/attn/Unsqueeze_11" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_11_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="294" name="/blocks.0/attn/Concat_5" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/blocks.0/attn/Concat_5_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="295" name="/blocks.0/attn/Reshape_6" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Reshape_6_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="296" name="/blocks.0/attn/Constant_27" type="Const" version="opset1">
			<data element_type="f32" shape="1" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" names="/blocks.0/attn/Constant_27_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="297" name="/blocks.0/attn/Shape_6" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.0/attn/Shape_6_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="298" name="/blocks.0/attn/Constant_25" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_25_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="299" name="/blocks.0/attn/Constant_26" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108760" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_26_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="300" name="Constant_14153" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="301" name="ShapeOf_14154" type="ShapeOf" version="opset3">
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
		<layer id="302" name="Broadcast_14155" type="Broadcast" version="opset3">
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
		<layer id="303" name="Constant_14159" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="304" name="/blocks.0/attn/Slice_3" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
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
				<port id="5" precision="I64" names="/blocks.0/attn/Slice_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="305" name="/blocks.0/attn/Cast_2" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.0/attn/Cast_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="306" name="/blocks.0/attn/Sqrt" type="Sqrt" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.0/attn/Sqrt_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="307" name="/blocks.0/attn/Div_1" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Div_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="308" name="/blocks.0/attn/Cast_3" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.0/attn/Cast_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="309" name="/blocks.0/attn/Sqrt_1" type="Sqrt" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.0/attn/Sqrt_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="310" name="/blocks.0/attn/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Mul_1_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="311" name="/blocks.0/attn/Mul_1/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108808" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="312" name="/blocks.0/attn/Mul_1/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108812" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="313" name="/blocks.0/attn/Mul_1/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108808" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="314" name="/blocks.0/attn/Mul_1/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108812" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="315" name="/blocks.0/attn/Mul_1/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="316" name="/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_output_0" />
			</output>
		</layer>
		<layer id="317" name="Constant_13623" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="318" name="/blocks.0/attn/Gather_4" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/blocks.0/attn/Gather_4_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="319" name="/blocks.0/attn/Constant_19" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108816" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_19_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="320" name="Constant_668" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_510">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="321" name="/blocks.0/attn/Unsqueeze_5" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_5_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="322" name="Constant_670" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_512">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="323" name="/blocks.0/attn/Unsqueeze_6" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_6_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="324" name="/blocks.0/attn/Concat_3" type="Concat" version="opset1">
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
				<port id="3" precision="I64" names="/blocks.0/attn/Concat_3_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="325" name="/blocks.0/attn/Reshape_4" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Reshape_4_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="326" name="Constant_13862" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="327" name="/blocks.0/attn/Transpose_3" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Transpose_3_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="328" name="Constant_695" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_540">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="329" name="/blocks.0/attn/Unsqueeze_12" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_12_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="330" name="/blocks.0/attn/Constant_23" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_23_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="331" name="/blocks.0/attn/Shape_5" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.0/attn/Shape_5_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="332" name="/blocks.0/attn/Constant_21" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_21_output_0" />
			</output>
		</layer>
		<layer id="333" name="Constant_13983" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="334" name="/blocks.0/attn/Gather_6" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.0/attn/Gather_6_output_0" />
			</output>
		</layer>
		<layer id="335" name="Constant_698" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_544">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="336" name="/blocks.0/attn/Unsqueeze_13" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_13_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="337" name="Constant_700" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_546">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="338" name="/blocks.0/attn/Unsqueeze_14" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_14_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="339" name="/blocks.0/attn/Concat_6" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/blocks.0/attn/Concat_6_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="340" name="/blocks.0/attn/Reshape_7" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Reshape_7_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="341" name="Constant_14166" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="108824" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="342" name="/blocks.0/attn/Transpose_5" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Transpose_5_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="343" name="/blocks.0/attn/Sqrt_2" type="Sqrt" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.0/attn/Sqrt_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="344" name="/blocks.0/attn/Mul_2" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Mul_2_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="345" name="/blocks.0/attn/Mul_2/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108856" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="346" name="/blocks.0/attn/Mul_2/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108860" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="347" name="/blocks.0/attn/Mul_2/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108856" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="348" name="/blocks.0/attn/Mul_2/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108860" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="349" name="/blocks.0/attn/Mul_2/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="350" name="/blocks.0/attn/MatMul_1" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/MatMul_1_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="351" name="/blocks.0/attn/Softmax" type="SoftMax" version="opset8">
			<data axis="-1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.0/attn/Softmax_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="352" name="/blocks.0/attn/Softmax/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="104" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="353" name="/blocks.0/attn/Softmax/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108864" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="354" name="/blocks.0/attn/Softmax/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="104" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="355" name="/blocks.0/attn/Softmax/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108864" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="356" name="/blocks.0/attn/Softmax/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="357" name="/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_3_output_0" />
			</output>
		</layer>
		<layer id="358" name="Constant_13625" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="359" name="/blocks.0/attn/Gather_5" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/blocks.0/attn/Gather_5_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="360" name="/blocks.0/attn/Constant_20" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108816" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_20_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="361" name="Constant_676" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_520">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="362" name="/blocks.0/attn/Unsqueeze_7" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_7_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="363" name="Constant_678" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_522">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="364" name="/blocks.0/attn/Unsqueeze_8" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_8_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="365" name="/blocks.0/attn/Concat_4" type="Concat" version="opset1">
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
				<port id="3" precision="I64" names="/blocks.0/attn/Concat_4_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="366" name="/blocks.0/attn/Reshape_5" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Reshape_5_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="367" name="Constant_13979" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="368" name="/blocks.0/attn/Transpose_4" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Transpose_4_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="369" name="Constant_703" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_549">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="370" name="/blocks.0/attn/Unsqueeze_15" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_15_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="371" name="/blocks.0/attn/Constant_24" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_24_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="372" name="Constant_706" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_553">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="373" name="/blocks.0/attn/Unsqueeze_16" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_16_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="374" name="Constant_708" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_555">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="375" name="/blocks.0/attn/Unsqueeze_17" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_17_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="376" name="/blocks.0/attn/Concat_7" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/blocks.0/attn/Concat_7_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="377" name="/blocks.0/attn/Reshape_8" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Reshape_8_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="378" name="/blocks.0/attn/Reshape_8/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108868" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="379" name="/blocks.0/attn/Reshape_8/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108872" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="380" name="/blocks.0/attn/Reshape_8/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108868" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="381" name="/blocks.0/attn/Reshape_8/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108872" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="382" name="/blocks.0/attn/Reshape_8/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="383" name="/blocks.0/attn/MatMul_2" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/MatMul_2_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="384" name="Constant_14175" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="108880" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="385" name="/blocks.0/attn/Transpose_6" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Transpose_6_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="386" name="/blocks.0/attn/Mul_3" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Mul_3_output_0" />
			</output>
		</layer>
		<layer id="387" name="Constant_732" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_579">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="388" name="/blocks.0/attn/Unsqueeze_18" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_18_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="389" name="Constant_734" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_581">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="390" name="/blocks.0/attn/Unsqueeze_19" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_19_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="391" name="/blocks.0/attn/Concat_8" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Concat_8_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="392" name="/blocks.0/attn/Reshape_9" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Reshape_9_output_0">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="393" name="/blocks.0/attn/Reshape_9/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108912" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="394" name="/blocks.0/attn/Reshape_9/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108916" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="395" name="/blocks.0/attn/Reshape_9/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108912" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="396" name="/blocks.0/attn/Reshape_9/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108916" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="397" name="/blocks.0/attn/Reshape_9/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="398" name="Constant_102718" type="Const" version="opset1">
			<data element_type="i8" shape="96, 96" offset="108920" size="9216" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="399" name="Convert_102719" type="Convert" version="opset1">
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
		<layer id="400" name="Constant_102720" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1" offset="118136" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="401" name="/blocks.0/attn/Gemm/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="402" name="/blocks.0/attn/Gemm/WithoutBiases" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="403" name="Constant_14248" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="404" name="Multiply_14251" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="405" name="Constant_14249" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="406" name="mmr.blocks.0.attn.out_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="118520" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.0.attn.out_proj.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="407" name="Multiply_14252" type="Multiply" version="opset1">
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
		<layer id="408" name="/blocks.0/attn/Gemm" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Gemm_output_0">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="409" name="Constant_742" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_589">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="410" name="/blocks.0/attn/Unsqueeze_20" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_20_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="411" name="Constant_744" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_591">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="412" name="/blocks.0/attn/Unsqueeze_21" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_21_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="413" name="/blocks.0/attn/Shape_7" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.0/attn/Shape_7_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="414" name="/blocks.0/attn/Constant_28" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.0/attn/Constant_28_output_0" />
			</output>
		</layer>
		<layer id="415" name="Constant_14256" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="416" name="/blocks.0/attn/Gather_7" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.0/attn/Gather_7_output_0" />
			</output>
		</layer>
		<layer id="417" name="Constant_746" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_593">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="418" name="/blocks.0/attn/Unsqueeze_22" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.0/attn/Unsqueeze_22_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="419" name="/blocks.0/attn/Concat_9" type="Concat" version="opset1">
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
				<port id="3" precision="I64" names="/blocks.0/attn/Concat_9_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="420" name="/blocks.0/attn/Reshape_10" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Reshape_10_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="421" name="Constant_14266" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="422" name="/blocks.0/attn/Transpose_7" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/attn/Transpose_7_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="423" name="/blocks.0/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/Mul_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="424" name="/blocks.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/Add_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="425" name="mmr.blocks.0.gamma2" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="118904" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.0.gamma2">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="426" name="mmr.blocks.0.mlp.2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="119288" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="427" name="mmr.blocks.0.mlp.0.bias" type="Const" version="opset1">
			<data element_type="f32" shape="384" offset="119672" size="1536" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.0.mlp.0.bias">
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="428" name="Constant_14275" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="429" name="Constant_14274" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="430" name="Constant_14273" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="431" name="Range_14276" type="Range" version="opset4">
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
		<layer id="432" name="MVN_14277" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="433" name="mmr.blocks.0.norm2.weight" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="121208" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.0.norm2.weight">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="434" name="Multiply_14285" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="435" name="mmr.blocks.0.norm2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="121592" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.0.norm2.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="436" name="/blocks.0/norm2/LayerNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/norm2/LayerNormalization_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="437" name="/blocks.0/norm2/LayerNormalization/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="121976" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="438" name="/blocks.0/norm2/LayerNormalization/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="121980" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="439" name="/blocks.0/norm2/LayerNormalization/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="121976" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="440" name="/blocks.0/norm2/LayerNormalization/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="121980" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="441" name="/blocks.0/norm2/LayerNormalization/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="442" name="Constant_102722" type="Const" version="opset1">
			<data element_type="i8" shape="96, 384" offset="121984" size="36864" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="443" name="Convert_102723" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="444" name="Constant_102724" type="Const" version="opset1">
			<data element_type="f32" shape="1, 384" offset="158848" size="1536" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="445" name="/blocks.0/mlp/mlp.0/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="446" name="/blocks.0/mlp/mlp.0/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/mlp/mlp.0/MatMul_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="447" name="/blocks.0/mlp/mlp.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/mlp/mlp.0/Add_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="448" name="/blocks.0/mlp/mlp.1/Constant" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="160384" size="4" />
			<output>
				<port id="0" precision="FP32" names="/blocks.0/mlp/mlp.1/Constant_output_0" />
			</output>
		</layer>
		<layer id="449" name="/blocks.0/mlp/mlp.1/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/mlp/mlp.1/Div_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="450" name="/blocks.0/mlp/mlp.1/Erf" type="Erf" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.0/mlp/mlp.1/Erf_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="451" name="/blocks.0/mlp/mlp.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" names="/blocks.0/mlp/mlp.1/Constant_1_output_0" />
			</output>
		</layer>
		<layer id="452" name="/blocks.0/mlp/mlp.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/mlp/mlp.1/Add_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="453" name="/blocks.0/mlp/mlp.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/mlp/mlp.1/Mul_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="454" name="/blocks.0/mlp/mlp.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="160388" size="4" />
			<output>
				<port id="0" precision="FP32" names="/blocks.0/mlp/mlp.1/Constant_2_output_0" />
			</output>
		</layer>
		<layer id="455" name="/blocks.0/mlp/mlp.1/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/mlp/mlp.1/Mul_1_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="456" name="/blocks.0/mlp/mlp.1/Mul_1/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="160392" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="457" name="/blocks.0/mlp/mlp.1/Mul_1/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="160396" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="458" name="/blocks.0/mlp/mlp.1/Mul_1/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="160392" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="459" name="/blocks.0/mlp/mlp.1/Mul_1/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="160396" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="460" name="/blocks.0/mlp/mlp.1/Mul_1/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="461" name="Constant_102726" type="Const" version="opset1">
			<data element_type="i8" shape="384, 96" offset="160400" size="36864" />
			<output>
				<port id="0" precision="I8">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="462" name="Convert_102727" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="463" name="Constant_102728" type="Const" version="opset1">
			<data element_type="f32" shape="1, 96" offset="197264" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="464" name="/blocks.0/mlp/mlp.2/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>384</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="465" name="/blocks.0/mlp/mlp.2/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/mlp/mlp.2/MatMul_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="466" name="/blocks.0/mlp/mlp.2/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/mlp/mlp.2/Add_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="467" name="/blocks.0/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/Mul_1_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="468" name="/blocks.0/Add_1" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.0/Add_1_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="469" name="mmr.blocks.1.gamma1" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="197648" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.1.gamma1">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="470" name="mmr.blocks.1.attn.in_proj_bias" type="Const" version="opset1">
			<data element_type="f32" shape="288" offset="198032" size="1152" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.1.attn.in_proj_bias">
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="471" name="Constant_14310" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="472" name="Constant_14309" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="473" name="Constant_14308" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="474" name="Range_14311" type="Range" version="opset4">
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
		<layer id="475" name="MVN_14312" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="476" name="mmr.blocks.1.norm1.weight" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="199184" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.1.norm1.weight">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="477" name="Multiply_14320" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="478" name="mmr.blocks.1.norm1.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="199568" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.1.norm1.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="479" name="/blocks.1/norm1/LayerNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/norm1/LayerNormalization_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="480" name="Constant_14322" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="481" name="/blocks.1/attn/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Transpose_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="482" name="/blocks.1/attn/Transpose/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="199952" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="483" name="/blocks.1/attn/Transpose/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="199956" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="484" name="/blocks.1/attn/Transpose/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="199952" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="485" name="/blocks.1/attn/Transpose/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="199956" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="486" name="/blocks.1/attn/Transpose/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="487" name="Constant_102730" type="Const" version="opset1">
			<data element_type="i8" shape="96, 288" offset="199960" size="27648" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="488" name="Convert_102731" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="489" name="Constant_102732" type="Const" version="opset1">
			<data element_type="f32" shape="1, 288" offset="227608" size="1152" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="490" name="/blocks.1/attn/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>288</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="491" name="/blocks.1/attn/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/MatMul_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="492" name="/blocks.1/attn/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>288</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Add_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="493" name="/blocks.1/attn/Shape_4" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.1/attn/Shape_4_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="494" name="/blocks.1/attn/Constant_11" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_11_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="495" name="/blocks.1/attn/Constant_9" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_9_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="496" name="/blocks.1/attn/Constant_10" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="520" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_10_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="497" name="/blocks.1/attn/Mod" type="FloorMod" version="opset1">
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
				<port id="2" precision="I64" names="/blocks.1/attn/Mod_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="498" name="/blocks.1/attn/Constant_12" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_12_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="499" name="/blocks.1/attn/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Reshape_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="500" name="Constant_14368" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="501" name="ShapeOf_14369" type="ShapeOf" version="opset3">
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
		<layer id="502" name="Broadcast_14370" type="Broadcast" version="opset3">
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
		<layer id="503" name="Constant_14374" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="504" name="/blocks.1/attn/Slice_1" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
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
				<port id="5" precision="I64" names="/blocks.1/attn/Slice_1_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="505" name="/blocks.1/attn/Constant_8" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="520" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_8_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="506" name="/blocks.1/attn/Shape_3" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.1/attn/Shape_3_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="507" name="/blocks.1/attn/Constant_5" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_5_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="508" name="/blocks.1/attn/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108760" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_6_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="509" name="Constant_14344" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="510" name="ShapeOf_14345" type="ShapeOf" version="opset3">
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
		<layer id="511" name="Broadcast_14346" type="Broadcast" version="opset3">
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
		<layer id="512" name="/blocks.1/attn/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="513" name="/blocks.1/attn/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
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
				<port id="5" precision="I64" names="/blocks.1/attn/Slice_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="514" name="/blocks.1/attn/Constant_7" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_7_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="515" name="/blocks.1/attn/Squeeze" type="Squeeze" version="opset1">
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Squeeze_output_0" />
			</output>
		</layer>
		<layer id="516" name="Constant_793" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_644">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="517" name="/blocks.1/attn/Unsqueeze" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="518" name="/blocks.1/attn/Concat" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Concat_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="519" name="/blocks.1/attn/Constant_13" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_13_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="520" name="/blocks.1/attn/Add_1" type="Add" version="opset1">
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
				<port id="2" precision="I64" names="/blocks.1/attn/Add_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="521" name="/blocks.1/attn/Constant_14" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_14_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="522" name="/blocks.1/attn/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Reshape_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="523" name="/blocks.1/attn/Constant_15" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108760" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_15_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="524" name="Constant_14381" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="525" name="ShapeOf_14382" type="ShapeOf" version="opset3">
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
		<layer id="526" name="Broadcast_14383" type="Broadcast" version="opset3">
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
		<layer id="527" name="Constant_14387" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="528" name="/blocks.1/attn/Slice_2" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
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
				<port id="5" precision="I64" names="/blocks.1/attn/Slice_2_output_0">
					<dim>0</dim>
				</port>
			</output>
		</layer>
		<layer id="529" name="/blocks.1/attn/Concat_1" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
				<port id="2" precision="I64">
					<dim>0</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.1/attn/Concat_1_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="530" name="/blocks.1/attn/Reshape_2" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Reshape_2_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="531" name="/blocks.1/attn/Constant_16" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_16_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="532" name="/blocks.1/attn/Unsqueeze_1" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Unsqueeze_1_output_0">
					<dim>1</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="533" name="Constant_14393" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="108768" size="40" />
			<output>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="534" name="/blocks.1/attn/Transpose_1" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Transpose_1_output_0">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="535" name="/blocks.1/attn/Constant_17" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="520" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_17_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="536" name="/blocks.1/attn/Squeeze_1" type="Squeeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Squeeze_1_output_0">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="537" name="Constant_14397" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="538" name="/blocks.1/attn/Gather_3" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/blocks.1/attn/Gather_3_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="539" name="/blocks.1/attn/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.1/attn/Shape_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="540" name="/blocks.1/attn/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_output_0" />
			</output>
		</layer>
		<layer id="541" name="Constant_14326" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="542" name="/blocks.1/attn/Gather" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.1/attn/Gather_output_0" />
			</output>
		</layer>
		<layer id="543" name="Constant_822" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_675">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="544" name="/blocks.1/attn/Unsqueeze_2" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="545" name="/blocks.1/attn/Shape_1" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.1/attn/Shape_1_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="546" name="/blocks.1/attn/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_1_output_0" />
			</output>
		</layer>
		<layer id="547" name="Constant_14330" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="548" name="/blocks.1/attn/Gather_1" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.1/attn/Gather_1_output_0" />
			</output>
		</layer>
		<layer id="549" name="/blocks.1/attn/Constant_18" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_18_output_0" />
			</output>
		</layer>
		<layer id="550" name="/blocks.1/attn/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Mul_output_0" />
			</output>
		</layer>
		<layer id="551" name="Constant_824" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_677">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="552" name="/blocks.1/attn/Unsqueeze_3" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="553" name="/blocks.1/attn/Shape_2" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.1/attn/Shape_2_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="554" name="/blocks.1/attn/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_2_output_0" />
			</output>
		</layer>
		<layer id="555" name="Constant_14334" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="556" name="/blocks.1/attn/Gather_2" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.1/attn/Gather_2_output_0" />
			</output>
		</layer>
		<layer id="557" name="/blocks.1/attn/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_3_output_0" />
			</output>
		</layer>
		<layer id="558" name="/blocks.1/attn/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Div_output_0" />
			</output>
		</layer>
		<layer id="559" name="/blocks.1/attn/Cast" type="Convert" version="opset1">
			<data destination_type="i64" />
			<input>
				<port id="0" precision="I64" />
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.1/attn/Cast_output_0" />
			</output>
		</layer>
		<layer id="560" name="/blocks.1/attn/Cast_1" type="Convert" version="opset1">
			<data destination_type="i64" />
			<input>
				<port id="0" precision="I64" />
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.1/attn/Cast_1_output_0" />
			</output>
		</layer>
		<layer id="561" name="Constant_826" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_679">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="562" name="/blocks.1/attn/Unsqueeze_4" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="563" name="/blocks.1/attn/Concat_2" type="Concat" version="opset1">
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
				<port id="3" precision="I64" names="/blocks.1/attn/Concat_2_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="564" name="/blocks.1/attn/Reshape_3" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Reshape_3_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="565" name="Constant_14521" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="566" name="/blocks.1/attn/Transpose_2" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Transpose_2_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="567" name="Constant_850" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_707">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="568" name="/blocks.1/attn/Unsqueeze_9" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_9_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="569" name="/blocks.1/attn/Constant_22" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_22_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="570" name="Constant_853" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_711">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="571" name="/blocks.1/attn/Unsqueeze_10" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_10_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="572" name="Constant_855" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_713">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="573" name="/blocks.1/attn/Unsqueeze_11" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_11_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="574" name="/blocks.1/attn/Concat_5" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/blocks.1/attn/Concat_5_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="575" name="/blocks.1/attn/Reshape_6" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Reshape_6_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="576" name="/blocks.1/attn/Constant_27" type="Const" version="opset1">
			<data element_type="f32" shape="1" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" names="/blocks.1/attn/Constant_27_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="577" name="/blocks.1/attn/Shape_6" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.1/attn/Shape_6_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="578" name="/blocks.1/attn/Constant_25" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_25_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="579" name="/blocks.1/attn/Constant_26" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108760" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_26_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="580" name="Constant_14929" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="581" name="ShapeOf_14930" type="ShapeOf" version="opset3">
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
		<layer id="582" name="Broadcast_14931" type="Broadcast" version="opset3">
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
		<layer id="583" name="Constant_14935" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="584" name="/blocks.1/attn/Slice_3" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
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
				<port id="5" precision="I64" names="/blocks.1/attn/Slice_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="585" name="/blocks.1/attn/Cast_2" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.1/attn/Cast_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="586" name="/blocks.1/attn/Sqrt" type="Sqrt" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.1/attn/Sqrt_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="587" name="/blocks.1/attn/Div_1" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Div_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="588" name="/blocks.1/attn/Cast_3" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.1/attn/Cast_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="589" name="/blocks.1/attn/Sqrt_1" type="Sqrt" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.1/attn/Sqrt_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="590" name="/blocks.1/attn/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Mul_1_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="591" name="/blocks.1/attn/Mul_1/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228760" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="592" name="/blocks.1/attn/Mul_1/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228764" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="593" name="/blocks.1/attn/Mul_1/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228760" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="594" name="/blocks.1/attn/Mul_1/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228764" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="595" name="/blocks.1/attn/Mul_1/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="596" name="Constant_14399" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="597" name="/blocks.1/attn/Gather_4" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/blocks.1/attn/Gather_4_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="598" name="/blocks.1/attn/Constant_19" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108816" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_19_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="599" name="Constant_832" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_687">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="600" name="/blocks.1/attn/Unsqueeze_5" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_5_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="601" name="Constant_834" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_689">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="602" name="/blocks.1/attn/Unsqueeze_6" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_6_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="603" name="/blocks.1/attn/Concat_3" type="Concat" version="opset1">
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
				<port id="3" precision="I64" names="/blocks.1/attn/Concat_3_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="604" name="/blocks.1/attn/Reshape_4" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Reshape_4_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="605" name="Constant_14638" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="606" name="/blocks.1/attn/Transpose_3" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Transpose_3_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="607" name="Constant_859" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_717">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="608" name="/blocks.1/attn/Unsqueeze_12" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_12_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="609" name="/blocks.1/attn/Constant_23" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_23_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="610" name="/blocks.1/attn/Shape_5" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.1/attn/Shape_5_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="611" name="/blocks.1/attn/Constant_21" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_21_output_0" />
			</output>
		</layer>
		<layer id="612" name="Constant_14759" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="613" name="/blocks.1/attn/Gather_6" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.1/attn/Gather_6_output_0" />
			</output>
		</layer>
		<layer id="614" name="Constant_862" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_721">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="615" name="/blocks.1/attn/Unsqueeze_13" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_13_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="616" name="Constant_864" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_723">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="617" name="/blocks.1/attn/Unsqueeze_14" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_14_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="618" name="/blocks.1/attn/Concat_6" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/blocks.1/attn/Concat_6_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="619" name="/blocks.1/attn/Reshape_7" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Reshape_7_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="620" name="Constant_14942" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="108824" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="621" name="/blocks.1/attn/Transpose_5" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Transpose_5_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="622" name="/blocks.1/attn/Sqrt_2" type="Sqrt" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.1/attn/Sqrt_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="623" name="/blocks.1/attn/Mul_2" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Mul_2_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="624" name="/blocks.1/attn/Mul_2/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228768" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="625" name="/blocks.1/attn/Mul_2/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228772" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="626" name="/blocks.1/attn/Mul_2/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228768" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="627" name="/blocks.1/attn/Mul_2/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228772" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="628" name="/blocks.1/attn/Mul_2/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="629" name="/blocks.1/attn/MatMul_1" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/MatMul_1_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="630" name="/blocks.1/attn/Softmax" type="SoftMax" version="opset8">
			<data axis="-1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.1/attn/Softmax_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="631" name="/blocks.1/attn/Softmax/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="104" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="632" name="/blocks.1/attn/Softmax/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228776" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="633" name="/blocks.1/attn/Softmax/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="104" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="634" name="/blocks.1/attn/Softmax/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228776" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="635" name="/blocks.1/attn/Softmax/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="636" name="Constant_14401" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="637" name="/blocks.1/attn/Gather_5" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/blocks.1/attn/Gather_5_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="638" name="/blocks.1/attn/Constant_20" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108816" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_20_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="639" name="Constant_840" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_697">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="640" name="/blocks.1/attn/Unsqueeze_7" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_7_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="641" name="Constant_842" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_699">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="642" name="/blocks.1/attn/Unsqueeze_8" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_8_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="643" name="/blocks.1/attn/Concat_4" type="Concat" version="opset1">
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
				<port id="3" precision="I64" names="/blocks.1/attn/Concat_4_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="644" name="/blocks.1/attn/Reshape_5" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Reshape_5_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="645" name="Constant_14755" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="646" name="/blocks.1/attn/Transpose_4" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Transpose_4_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="647" name="Constant_867" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_726">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="648" name="/blocks.1/attn/Unsqueeze_15" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_15_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="649" name="/blocks.1/attn/Constant_24" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_24_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="650" name="Constant_870" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_730">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="651" name="/blocks.1/attn/Unsqueeze_16" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_16_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="652" name="Constant_872" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_732">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="653" name="/blocks.1/attn/Unsqueeze_17" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_17_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="654" name="/blocks.1/attn/Concat_7" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/blocks.1/attn/Concat_7_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="655" name="/blocks.1/attn/Reshape_8" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Reshape_8_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="656" name="/blocks.1/attn/Reshape_8/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228780" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="657" name="/blocks.1/attn/Reshape_8/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228784" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="658" name="/blocks.1/attn/Reshape_8/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228780" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="659" name="/blocks.1/attn/Reshape_8/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228784" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="660" name="/blocks.1/attn/Reshape_8/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="661" name="/blocks.1/attn/MatMul_2" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/MatMul_2_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="662" name="Constant_14951" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="108880" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="663" name="/blocks.1/attn/Transpose_6" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Transpose_6_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="664" name="/blocks.1/attn/Mul_3" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Mul_3_output_0" />
			</output>
		</layer>
		<layer id="665" name="Constant_896" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_756">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="666" name="/blocks.1/attn/Unsqueeze_18" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_18_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="667" name="Constant_898" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_758">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="668" name="/blocks.1/attn/Unsqueeze_19" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_19_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="669" name="/blocks.1/attn/Concat_8" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Concat_8_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="670" name="/blocks.1/attn/Reshape_9" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Reshape_9_output_0">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="671" name="/blocks.1/attn/Reshape_9/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228788" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="672" name="/blocks.1/attn/Reshape_9/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228792" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="673" name="/blocks.1/attn/Reshape_9/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228788" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="674" name="/blocks.1/attn/Reshape_9/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="228792" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="675" name="/blocks.1/attn/Reshape_9/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="676" name="Constant_102734" type="Const" version="opset1">
			<data element_type="i8" shape="96, 96" offset="228796" size="9216" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="677" name="Convert_102735" type="Convert" version="opset1">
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
		<layer id="678" name="Constant_102736" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1" offset="238012" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="679" name="/blocks.1/attn/Gemm/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="680" name="/blocks.1/attn/Gemm/WithoutBiases" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="681" name="Constant_15024" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="682" name="Multiply_15027" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="683" name="Constant_15025" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="684" name="mmr.blocks.1.attn.out_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="238396" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.1.attn.out_proj.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="685" name="Multiply_15028" type="Multiply" version="opset1">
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
		<layer id="686" name="/blocks.1/attn/Gemm" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Gemm_output_0">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="687" name="Constant_906" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_766">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="688" name="/blocks.1/attn/Unsqueeze_20" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_20_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="689" name="Constant_908" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_768">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="690" name="/blocks.1/attn/Unsqueeze_21" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_21_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="691" name="/blocks.1/attn/Shape_7" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.1/attn/Shape_7_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="692" name="/blocks.1/attn/Constant_28" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.1/attn/Constant_28_output_0" />
			</output>
		</layer>
		<layer id="693" name="Constant_15032" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="694" name="/blocks.1/attn/Gather_7" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.1/attn/Gather_7_output_0" />
			</output>
		</layer>
		<layer id="695" name="Constant_910" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_770">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="696" name="/blocks.1/attn/Unsqueeze_22" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.1/attn/Unsqueeze_22_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="697" name="/blocks.1/attn/Concat_9" type="Concat" version="opset1">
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
				<port id="3" precision="I64" names="/blocks.1/attn/Concat_9_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="698" name="/blocks.1/attn/Reshape_10" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Reshape_10_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="699" name="Constant_15042" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="700" name="/blocks.1/attn/Transpose_7" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/attn/Transpose_7_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="701" name="/blocks.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/Mul_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="702" name="/blocks.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/Add_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="703" name="mmr.blocks.1.gamma2" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="238780" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.1.gamma2">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="704" name="mmr.blocks.1.mlp.2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="239164" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="705" name="mmr.blocks.1.mlp.0.bias" type="Const" version="opset1">
			<data element_type="f32" shape="384" offset="239548" size="1536" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.1.mlp.0.bias">
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="706" name="Constant_15051" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="707" name="Constant_15050" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="708" name="Constant_15049" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="709" name="Range_15052" type="Range" version="opset4">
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
		<layer id="710" name="MVN_15053" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="711" name="mmr.blocks.1.norm2.weight" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="241084" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.1.norm2.weight">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="712" name="Multiply_15061" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="713" name="mmr.blocks.1.norm2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="241468" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.1.norm2.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="714" name="/blocks.1/norm2/LayerNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/norm2/LayerNormalization_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="715" name="/blocks.1/norm2/LayerNormalization/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="241852" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="716" name="/blocks.1/norm2/LayerNormalization/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="241856" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="717" name="/blocks.1/norm2/LayerNormalization/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="241852" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="718" name="/blocks.1/norm2/LayerNormalization/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="241856" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="719" name="/blocks.1/norm2/LayerNormalization/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="720" name="Constant_102738" type="Const" version="opset1">
			<data element_type="i8" shape="96, 384" offset="241860" size="36864" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="721" name="Convert_102739" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="722" name="Constant_102740" type="Const" version="opset1">
			<data element_type="f32" shape="1, 384" offset="278724" size="1536" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="723" name="/blocks.1/mlp/mlp.0/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="724" name="/blocks.1/mlp/mlp.0/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/mlp/mlp.0/MatMul_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="725" name="/blocks.1/mlp/mlp.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/mlp/mlp.0/Add_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="726" name="/blocks.1/mlp/mlp.1/Constant" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="160384" size="4" />
			<output>
				<port id="0" precision="FP32" names="/blocks.1/mlp/mlp.1/Constant_output_0" />
			</output>
		</layer>
		<layer id="727" name="/blocks.1/mlp/mlp.1/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/mlp/mlp.1/Div_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="728" name="/blocks.1/mlp/mlp.1/Erf" type="Erf" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.1/mlp/mlp.1/Erf_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="729" name="/blocks.1/mlp/mlp.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" names="/blocks.1/mlp/mlp.1/Constant_1_output_0" />
			</output>
		</layer>
		<layer id="730" name="/blocks.1/mlp/mlp.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/mlp/mlp.1/Add_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="731" name="/blocks.1/mlp/mlp.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/mlp/mlp.1/Mul_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="732" name="/blocks.1/mlp/mlp.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="160388" size="4" />
			<output>
				<port id="0" precision="FP32" names="/blocks.1/mlp/mlp.1/Constant_2_output_0" />
			</output>
		</layer>
		<layer id="733" name="/blocks.1/mlp/mlp.1/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/mlp/mlp.1/Mul_1_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="734" name="/blocks.1/mlp/mlp.1/Mul_1/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="280260" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="735" name="/blocks.1/mlp/mlp.1/Mul_1/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="280264" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="736" name="/blocks.1/mlp/mlp.1/Mul_1/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="280260" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="737" name="/blocks.1/mlp/mlp.1/Mul_1/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="280264" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="738" name="/blocks.1/mlp/mlp.1/Mul_1/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="739" name="Constant_102742" type="Const" version="opset1">
			<data element_type="i8" shape="384, 96" offset="280268" size="36864" />
			<output>
				<port id="0" precision="I8">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="740" name="Convert_102743" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="741" name="Constant_102744" type="Const" version="opset1">
			<data element_type="f32" shape="1, 96" offset="317132" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="742" name="/blocks.1/mlp/mlp.2/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>384</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="743" name="/blocks.1/mlp/mlp.2/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/mlp/mlp.2/MatMul_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="744" name="/blocks.1/mlp/mlp.2/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/mlp/mlp.2/Add_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="745" name="/blocks.1/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/Mul_1_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="746" name="/blocks.1/Add_1" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.1/Add_1_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="747" name="mmr.blocks.2.gamma1" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="317516" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.2.gamma1">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="748" name="mmr.blocks.2.attn.in_proj_bias" type="Const" version="opset1">
			<data element_type="f32" shape="288" offset="317900" size="1152" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.2.attn.in_proj_bias">
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="749" name="Constant_15086" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="750" name="Constant_15085" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="751" name="Constant_15084" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="752" name="Range_15087" type="Range" version="opset4">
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
		<layer id="753" name="MVN_15088" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="754" name="mmr.blocks.2.norm1.weight" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="319052" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.2.norm1.weight">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="755" name="Multiply_15096" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="756" name="mmr.blocks.2.norm1.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="319436" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.2.norm1.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="757" name="/blocks.2/norm1/LayerNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/norm1/LayerNormalization_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="758" name="Constant_15098" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="759" name="/blocks.2/attn/Transpose" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Transpose_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="760" name="/blocks.2/attn/Transpose/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="319820" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="761" name="/blocks.2/attn/Transpose/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="319824" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="762" name="/blocks.2/attn/Transpose/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="319820" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="763" name="/blocks.2/attn/Transpose/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="319824" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="764" name="/blocks.2/attn/Transpose/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="765" name="Constant_102746" type="Const" version="opset1">
			<data element_type="i8" shape="96, 288" offset="319828" size="27648" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="766" name="Convert_102747" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="767" name="Constant_102748" type="Const" version="opset1">
			<data element_type="f32" shape="1, 288" offset="347476" size="1152" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="768" name="/blocks.2/attn/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>288</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="769" name="/blocks.2/attn/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/MatMul_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="770" name="/blocks.2/attn/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>288</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Add_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
			</output>
		</layer>
		<layer id="771" name="/blocks.2/attn/Shape_4" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.2/attn/Shape_4_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="772" name="/blocks.2/attn/Constant_11" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_11_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="773" name="/blocks.2/attn/Constant_9" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_9_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="774" name="/blocks.2/attn/Constant_10" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="520" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_10_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="775" name="/blocks.2/attn/Mod" type="FloorMod" version="opset1">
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
				<port id="2" precision="I64" names="/blocks.2/attn/Mod_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="776" name="/blocks.2/attn/Constant_12" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_12_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="777" name="/blocks.2/attn/Reshape" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Reshape_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="778" name="Constant_15144" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="779" name="ShapeOf_15145" type="ShapeOf" version="opset3">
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
		<layer id="780" name="Broadcast_15146" type="Broadcast" version="opset3">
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
		<layer id="781" name="Constant_15150" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="782" name="/blocks.2/attn/Slice_1" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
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
				<port id="5" precision="I64" names="/blocks.2/attn/Slice_1_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="783" name="/blocks.2/attn/Constant_8" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="520" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_8_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="784" name="/blocks.2/attn/Shape_3" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.2/attn/Shape_3_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="785" name="/blocks.2/attn/Constant_5" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_5_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="786" name="/blocks.2/attn/Constant_6" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108760" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_6_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="787" name="Constant_15120" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="788" name="ShapeOf_15121" type="ShapeOf" version="opset3">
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
		<layer id="789" name="Broadcast_15122" type="Broadcast" version="opset3">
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
		<layer id="790" name="/blocks.2/attn/Constant_4" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="791" name="/blocks.2/attn/Slice" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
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
				<port id="5" precision="I64" names="/blocks.2/attn/Slice_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="792" name="/blocks.2/attn/Constant_7" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_7_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="793" name="/blocks.2/attn/Squeeze" type="Squeeze" version="opset1">
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Squeeze_output_0" />
			</output>
		</layer>
		<layer id="794" name="Constant_957" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_821">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="795" name="/blocks.2/attn/Unsqueeze" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="796" name="/blocks.2/attn/Concat" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Concat_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="797" name="/blocks.2/attn/Constant_13" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_13_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="798" name="/blocks.2/attn/Add_1" type="Add" version="opset1">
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
				<port id="2" precision="I64" names="/blocks.2/attn/Add_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="799" name="/blocks.2/attn/Constant_14" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_14_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="800" name="/blocks.2/attn/Reshape_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Reshape_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="801" name="/blocks.2/attn/Constant_15" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108760" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_15_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="802" name="Constant_15157" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="803" name="ShapeOf_15158" type="ShapeOf" version="opset3">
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
		<layer id="804" name="Broadcast_15159" type="Broadcast" version="opset3">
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
		<layer id="805" name="Constant_15163" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="806" name="/blocks.2/attn/Slice_2" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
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
				<port id="5" precision="I64" names="/blocks.2/attn/Slice_2_output_0">
					<dim>0</dim>
				</port>
			</output>
		</layer>
		<layer id="807" name="/blocks.2/attn/Concat_1" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
				<port id="2" precision="I64">
					<dim>0</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.2/attn/Concat_1_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="808" name="/blocks.2/attn/Reshape_2" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>288</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Reshape_2_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="809" name="/blocks.2/attn/Constant_16" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_16_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="810" name="/blocks.2/attn/Unsqueeze_1" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Unsqueeze_1_output_0">
					<dim>1</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="811" name="Constant_15169" type="Const" version="opset1">
			<data element_type="i64" shape="5" offset="108768" size="40" />
			<output>
				<port id="0" precision="I64">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="812" name="/blocks.2/attn/Transpose_1" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>3</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Transpose_1_output_0">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="813" name="/blocks.2/attn/Constant_17" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="520" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_17_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="814" name="/blocks.2/attn/Squeeze_1" type="Squeeze" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Squeeze_1_output_0">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="815" name="Constant_15173" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="816" name="/blocks.2/attn/Gather_3" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/blocks.2/attn/Gather_3_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="817" name="/blocks.2/attn/Shape" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.2/attn/Shape_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="818" name="/blocks.2/attn/Constant" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_output_0" />
			</output>
		</layer>
		<layer id="819" name="Constant_15102" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="820" name="/blocks.2/attn/Gather" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.2/attn/Gather_output_0" />
			</output>
		</layer>
		<layer id="821" name="Constant_986" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_852">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="822" name="/blocks.2/attn/Unsqueeze_2" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="823" name="/blocks.2/attn/Shape_1" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.2/attn/Shape_1_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="824" name="/blocks.2/attn/Constant_1" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_1_output_0" />
			</output>
		</layer>
		<layer id="825" name="Constant_15106" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="826" name="/blocks.2/attn/Gather_1" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.2/attn/Gather_1_output_0" />
			</output>
		</layer>
		<layer id="827" name="/blocks.2/attn/Constant_18" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_18_output_0" />
			</output>
		</layer>
		<layer id="828" name="/blocks.2/attn/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Mul_output_0" />
			</output>
		</layer>
		<layer id="829" name="Constant_988" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_854">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="830" name="/blocks.2/attn/Unsqueeze_3" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="831" name="/blocks.2/attn/Shape_2" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.2/attn/Shape_2_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="832" name="/blocks.2/attn/Constant_2" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_2_output_0" />
			</output>
		</layer>
		<layer id="833" name="Constant_15110" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="834" name="/blocks.2/attn/Gather_2" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.2/attn/Gather_2_output_0" />
			</output>
		</layer>
		<layer id="835" name="/blocks.2/attn/Constant_3" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_3_output_0" />
			</output>
		</layer>
		<layer id="836" name="/blocks.2/attn/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Div_output_0" />
			</output>
		</layer>
		<layer id="837" name="/blocks.2/attn/Cast" type="Convert" version="opset1">
			<data destination_type="i64" />
			<input>
				<port id="0" precision="I64" />
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.2/attn/Cast_output_0" />
			</output>
		</layer>
		<layer id="838" name="/blocks.2/attn/Cast_1" type="Convert" version="opset1">
			<data destination_type="i64" />
			<input>
				<port id="0" precision="I64" />
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.2/attn/Cast_1_output_0" />
			</output>
		</layer>
		<layer id="839" name="Constant_990" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_856">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="840" name="/blocks.2/attn/Unsqueeze_4" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_4_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="841" name="/blocks.2/attn/Concat_2" type="Concat" version="opset1">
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
				<port id="3" precision="I64" names="/blocks.2/attn/Concat_2_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="842" name="/blocks.2/attn/Reshape_3" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Reshape_3_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="843" name="Constant_15297" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="844" name="/blocks.2/attn/Transpose_2" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Transpose_2_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="845" name="Constant_1014" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_884">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="846" name="/blocks.2/attn/Unsqueeze_9" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_9_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="847" name="/blocks.2/attn/Constant_22" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_22_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="848" name="Constant_1017" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_888">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="849" name="/blocks.2/attn/Unsqueeze_10" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_10_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="850" name="Constant_1019" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_890">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="851" name="/blocks.2/attn/Unsqueeze_11" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_11_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="852" name="/blocks.2/attn/Concat_5" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/blocks.2/attn/Concat_5_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="853" name="/blocks.2/attn/Reshape_6" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Reshape_6_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="854" name="/blocks.2/attn/Constant_27" type="Const" version="opset1">
			<data element_type="f32" shape="1" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" names="/blocks.2/attn/Constant_27_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="855" name="/blocks.2/attn/Shape_6" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.2/attn/Shape_6_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="856" name="/blocks.2/attn/Constant_25" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_25_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="857" name="/blocks.2/attn/Constant_26" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108760" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_26_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="858" name="Constant_15705" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="859" name="ShapeOf_15706" type="ShapeOf" version="opset3">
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
		<layer id="860" name="Broadcast_15707" type="Broadcast" version="opset3">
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
		<layer id="861" name="Constant_15711" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="862" name="/blocks.2/attn/Slice_3" type="Slice" version="opset8">
			<input>
				<port id="0" precision="I64">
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
				<port id="5" precision="I64" names="/blocks.2/attn/Slice_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="863" name="/blocks.2/attn/Cast_2" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.2/attn/Cast_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="864" name="/blocks.2/attn/Sqrt" type="Sqrt" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.2/attn/Sqrt_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="865" name="/blocks.2/attn/Div_1" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Div_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="866" name="/blocks.2/attn/Cast_3" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.2/attn/Cast_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="867" name="/blocks.2/attn/Sqrt_1" type="Sqrt" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.2/attn/Sqrt_1_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="868" name="/blocks.2/attn/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Mul_1_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="869" name="/blocks.2/attn/Mul_1/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348628" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="870" name="/blocks.2/attn/Mul_1/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348632" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="871" name="/blocks.2/attn/Mul_1/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348628" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="872" name="/blocks.2/attn/Mul_1/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348632" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="873" name="/blocks.2/attn/Mul_1/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="874" name="Constant_15175" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="875" name="/blocks.2/attn/Gather_4" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/blocks.2/attn/Gather_4_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="876" name="/blocks.2/attn/Constant_19" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108816" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_19_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="877" name="Constant_996" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_864">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="878" name="/blocks.2/attn/Unsqueeze_5" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_5_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="879" name="Constant_998" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_866">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="880" name="/blocks.2/attn/Unsqueeze_6" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_6_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="881" name="/blocks.2/attn/Concat_3" type="Concat" version="opset1">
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
				<port id="3" precision="I64" names="/blocks.2/attn/Concat_3_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="882" name="/blocks.2/attn/Reshape_4" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Reshape_4_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="883" name="Constant_15414" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="884" name="/blocks.2/attn/Transpose_3" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Transpose_3_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="885" name="Constant_1023" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_894">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="886" name="/blocks.2/attn/Unsqueeze_12" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_12_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="887" name="/blocks.2/attn/Constant_23" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_23_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="888" name="/blocks.2/attn/Shape_5" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.2/attn/Shape_5_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="889" name="/blocks.2/attn/Constant_21" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_21_output_0" />
			</output>
		</layer>
		<layer id="890" name="Constant_15535" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="891" name="/blocks.2/attn/Gather_6" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.2/attn/Gather_6_output_0" />
			</output>
		</layer>
		<layer id="892" name="Constant_1026" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_898">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="893" name="/blocks.2/attn/Unsqueeze_13" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_13_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="894" name="Constant_1028" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_900">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="895" name="/blocks.2/attn/Unsqueeze_14" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_14_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="896" name="/blocks.2/attn/Concat_6" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/blocks.2/attn/Concat_6_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="897" name="/blocks.2/attn/Reshape_7" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Reshape_7_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="898" name="Constant_15718" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="108824" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="899" name="/blocks.2/attn/Transpose_5" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Transpose_5_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="900" name="/blocks.2/attn/Sqrt_2" type="Sqrt" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.2/attn/Sqrt_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="901" name="/blocks.2/attn/Mul_2" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Mul_2_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="902" name="/blocks.2/attn/Mul_2/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348636" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="903" name="/blocks.2/attn/Mul_2/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348640" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="904" name="/blocks.2/attn/Mul_2/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348636" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="905" name="/blocks.2/attn/Mul_2/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348640" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="906" name="/blocks.2/attn/Mul_2/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="907" name="/blocks.2/attn/MatMul_1" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
					<dim>180</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/MatMul_1_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="908" name="/blocks.2/attn/Softmax" type="SoftMax" version="opset8">
			<data axis="-1" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.2/attn/Softmax_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="909" name="/blocks.2/attn/Softmax/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="104" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="910" name="/blocks.2/attn/Softmax/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348644" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="911" name="/blocks.2/attn/Softmax/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="104" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="912" name="/blocks.2/attn/Softmax/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348644" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="913" name="/blocks.2/attn/Softmax/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="914" name="Constant_15177" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="915" name="/blocks.2/attn/Gather_5" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>3</dim>
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/blocks.2/attn/Gather_5_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="916" name="/blocks.2/attn/Constant_20" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="108816" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_20_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="917" name="Constant_1004" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_874">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="918" name="/blocks.2/attn/Unsqueeze_7" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_7_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="919" name="Constant_1006" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_876">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="920" name="/blocks.2/attn/Unsqueeze_8" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_8_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="921" name="/blocks.2/attn/Concat_4" type="Concat" version="opset1">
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
				<port id="3" precision="I64" names="/blocks.2/attn/Concat_4_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="922" name="/blocks.2/attn/Reshape_5" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Reshape_5_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="923" name="Constant_15531" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="924" name="/blocks.2/attn/Transpose_4" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Transpose_4_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="925" name="Constant_1031" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_903">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="926" name="/blocks.2/attn/Unsqueeze_15" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_15_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="927" name="/blocks.2/attn/Constant_24" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="528" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_24_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="928" name="Constant_1034" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_907">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="929" name="/blocks.2/attn/Unsqueeze_16" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_16_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="930" name="Constant_1036" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_909">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="931" name="/blocks.2/attn/Unsqueeze_17" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_17_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="932" name="/blocks.2/attn/Concat_7" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/blocks.2/attn/Concat_7_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="933" name="/blocks.2/attn/Reshape_8" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Reshape_8_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="934" name="/blocks.2/attn/Reshape_8/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348648" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="935" name="/blocks.2/attn/Reshape_8/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348652" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="936" name="/blocks.2/attn/Reshape_8/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348648" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="937" name="/blocks.2/attn/Reshape_8/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348652" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="938" name="/blocks.2/attn/Reshape_8/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="939" name="/blocks.2/attn/MatMul_2" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>180</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/MatMul_2_output_0">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="940" name="Constant_15727" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="108880" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="941" name="/blocks.2/attn/Transpose_6" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>4</dim>
					<dim>180</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Transpose_6_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
				</port>
			</output>
		</layer>
		<layer id="942" name="/blocks.2/attn/Mul_3" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Mul_3_output_0" />
			</output>
		</layer>
		<layer id="943" name="Constant_1060" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_933">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="944" name="/blocks.2/attn/Unsqueeze_18" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_18_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="945" name="Constant_1062" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_935">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="946" name="/blocks.2/attn/Unsqueeze_19" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_19_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="947" name="/blocks.2/attn/Concat_8" type="Concat" version="opset1">
			<data axis="0" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Concat_8_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="948" name="/blocks.2/attn/Reshape_9" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>4</dim>
					<dim>24</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Reshape_9_output_0">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="949" name="/blocks.2/attn/Reshape_9/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348656" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="950" name="/blocks.2/attn/Reshape_9/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348660" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="951" name="/blocks.2/attn/Reshape_9/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348656" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="952" name="/blocks.2/attn/Reshape_9/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="348660" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="953" name="/blocks.2/attn/Reshape_9/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="954" name="Constant_102750" type="Const" version="opset1">
			<data element_type="i8" shape="96, 96" offset="348664" size="9216" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="955" name="Convert_102751" type="Convert" version="opset1">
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
		<layer id="956" name="Constant_102752" type="Const" version="opset1">
			<data element_type="f32" shape="96, 1" offset="357880" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="957" name="/blocks.2/attn/Gemm/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="958" name="/blocks.2/attn/Gemm/WithoutBiases" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="959" name="Constant_15800" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="960" name="Multiply_15803" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="961" name="Constant_15801" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="962" name="mmr.blocks.2.attn.out_proj.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="358264" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.2.attn.out_proj.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="963" name="Multiply_15804" type="Multiply" version="opset1">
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
		<layer id="964" name="/blocks.2/attn/Gemm" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Gemm_output_0">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="965" name="Constant_1070" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_943">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="966" name="/blocks.2/attn/Unsqueeze_20" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_20_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="967" name="Constant_1072" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_945">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="968" name="/blocks.2/attn/Unsqueeze_21" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_21_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="969" name="/blocks.2/attn/Shape_7" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/blocks.2/attn/Shape_7_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="970" name="/blocks.2/attn/Constant_28" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/blocks.2/attn/Constant_28_output_0" />
			</output>
		</layer>
		<layer id="971" name="Constant_15808" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="972" name="/blocks.2/attn/Gather_7" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/blocks.2/attn/Gather_7_output_0" />
			</output>
		</layer>
		<layer id="973" name="Constant_1074" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_947">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="974" name="/blocks.2/attn/Unsqueeze_22" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/blocks.2/attn/Unsqueeze_22_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="975" name="/blocks.2/attn/Concat_9" type="Concat" version="opset1">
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
				<port id="3" precision="I64" names="/blocks.2/attn/Concat_9_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="976" name="/blocks.2/attn/Reshape_10" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Reshape_10_output_0">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="977" name="Constant_15818" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="79928" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="978" name="/blocks.2/attn/Transpose_7" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>180</dim>
					<dim>-1</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/attn/Transpose_7_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="979" name="/blocks.2/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/Mul_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="980" name="/blocks.2/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/Add_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="981" name="mmr.blocks.2.gamma2" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="358648" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.2.gamma2">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="982" name="mmr.blocks.2.mlp.2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="359032" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="983" name="mmr.blocks.2.mlp.0.bias" type="Const" version="opset1">
			<data element_type="f32" shape="384" offset="359416" size="1536" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.2.mlp.0.bias">
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="984" name="Constant_15827" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="985" name="Constant_15826" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="986" name="Constant_15825" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="987" name="Range_15828" type="Range" version="opset4">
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
		<layer id="988" name="MVN_15829" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="989" name="mmr.blocks.2.norm2.weight" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="360952" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.2.norm2.weight">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="990" name="Multiply_15837" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="991" name="mmr.blocks.2.norm2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="361336" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.blocks.2.norm2.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="992" name="/blocks.2/norm2/LayerNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/norm2/LayerNormalization_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="993" name="/blocks.2/norm2/LayerNormalization/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="361720" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="994" name="/blocks.2/norm2/LayerNormalization/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="361724" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="995" name="/blocks.2/norm2/LayerNormalization/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="361720" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="996" name="/blocks.2/norm2/LayerNormalization/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="361724" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="997" name="/blocks.2/norm2/LayerNormalization/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="998" name="Constant_102754" type="Const" version="opset1">
			<data element_type="i8" shape="96, 384" offset="361728" size="36864" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="999" name="Convert_102755" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="1000" name="Constant_102756" type="Const" version="opset1">
			<data element_type="f32" shape="1, 384" offset="398592" size="1536" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="1001" name="/blocks.2/mlp/mlp.0/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="1002" name="/blocks.2/mlp/mlp.0/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/mlp/mlp.0/MatMul_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="1003" name="/blocks.2/mlp/mlp.0/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/mlp/mlp.0/Add_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="1004" name="/blocks.2/mlp/mlp.1/Constant" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="160384" size="4" />
			<output>
				<port id="0" precision="FP32" names="/blocks.2/mlp/mlp.1/Constant_output_0" />
			</output>
		</layer>
		<layer id="1005" name="/blocks.2/mlp/mlp.1/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/mlp/mlp.1/Div_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="1006" name="/blocks.2/mlp/mlp.1/Erf" type="Erf" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/blocks.2/mlp/mlp.1/Erf_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="1007" name="/blocks.2/mlp/mlp.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" names="/blocks.2/mlp/mlp.1/Constant_1_output_0" />
			</output>
		</layer>
		<layer id="1008" name="/blocks.2/mlp/mlp.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/mlp/mlp.1/Add_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="1009" name="/blocks.2/mlp/mlp.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/mlp/mlp.1/Mul_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="1010" name="/blocks.2/mlp/mlp.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="160388" size="4" />
			<output>
				<port id="0" precision="FP32" names="/blocks.2/mlp/mlp.1/Constant_2_output_0" />
			</output>
		</layer>
		<layer id="1011" name="/blocks.2/mlp/mlp.1/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/mlp/mlp.1/Mul_1_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="1012" name="/blocks.2/mlp/mlp.1/Mul_1/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="400128" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1013" name="/blocks.2/mlp/mlp.1/Mul_1/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="400132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1014" name="/blocks.2/mlp/mlp.1/Mul_1/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="400128" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1015" name="/blocks.2/mlp/mlp.1/Mul_1/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="400132" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1016" name="/blocks.2/mlp/mlp.1/Mul_1/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
			</output>
		</layer>
		<layer id="1017" name="Constant_102758" type="Const" version="opset1">
			<data element_type="i8" shape="384, 96" offset="400136" size="36864" />
			<output>
				<port id="0" precision="I8">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1018" name="Convert_102759" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1019" name="Constant_102760" type="Const" version="opset1">
			<data element_type="f32" shape="1, 96" offset="437000" size="384" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1020" name="/blocks.2/mlp/mlp.2/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>384</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1021" name="/blocks.2/mlp/mlp.2/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>384</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>384</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/mlp/mlp.2/MatMul_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1022" name="/blocks.2/mlp/mlp.2/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/mlp/mlp.2/Add_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1023" name="/blocks.2/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/Mul_1_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1024" name="/blocks.2/Add_1" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/blocks.2/Add_1_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1025" name="Constant_15862" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1026" name="Constant_15861" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1027" name="Constant_15860" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1028" name="Range_15863" type="Range" version="opset4">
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
		<layer id="1029" name="MVN_15864" type="MVN" version="opset6">
			<data eps="9.9999997473787516e-06" normalize_variance="true" eps_mode="INSIDE_SQRT" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1030" name="mmr.norm.weight" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="437384" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.norm.weight">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1031" name="Multiply_15872" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1032" name="mmr.norm.bias" type="Const" version="opset1">
			<data element_type="f32" shape="96" offset="437768" size="384" />
			<output>
				<port id="0" precision="FP32" names="mmr.norm.bias">
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1033" name="/norm/LayerNormalization" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/norm/LayerNormalization_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1034" name="/norm/LayerNormalization/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="438152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1035" name="/norm/LayerNormalization/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="438156" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1036" name="/norm/LayerNormalization/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="438152" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1037" name="/norm/LayerNormalization/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="438156" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1038" name="/norm/LayerNormalization/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
			</output>
		</layer>
		<layer id="1039" name="Constant_102762" type="Const" version="opset1">
			<data element_type="i8" shape="96, 64" offset="438160" size="6144" />
			<output>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1040" name="Convert_102763" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>96</dim>
					<dim>64</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1041" name="Constant_102764" type="Const" version="opset1">
			<data element_type="f32" shape="1, 64" offset="444304" size="256" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1042" name="/out_proj/MatMul/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>96</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>96</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1043" name="/out_proj/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>96</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>96</dim>
					<dim>64</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/out_proj/MatMul_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1044" name="/out_proj/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>64</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>64</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/out_proj/Add_output_0">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1045" name="Constant_15878" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="444560" size="24" />
			<output>
				<port id="0" precision="I64">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1046" name="/Transpose_5" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>180</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Transpose_5_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>180</dim>
				</port>
			</output>
		</layer>
		<layer id="1047" name="Constant_1100" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_976">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1048" name="/Unsqueeze_20" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_20_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1049" name="/Constant_106" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_106_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1050" name="Constant_1103" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_980">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1051" name="/Unsqueeze_21" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_21_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1052" name="Constant_1105" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_982">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1053" name="/Unsqueeze_22" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_22_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1054" name="/Concat_15" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/Concat_15_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1055" name="/Reshape_25" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>180</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Reshape_25_output_0">
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1056" name="/Constant_89" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="512" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_89_output_0" />
			</output>
		</layer>
		<layer id="1057" name="/Constant_85" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_85_output_0" />
			</output>
		</layer>
		<layer id="1058" name="/Mul_7" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/Mul_7_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1059" name="/Sub_7" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Sub_7_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1060" name="/GreaterOrEqual_2" type="GreaterEqual" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/GreaterOrEqual_2_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1061" name="/And_5" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/And_5_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1062" name="/Shape_6" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_6_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1063" name="/Constant_93" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_93_output_0" />
			</output>
		</layer>
		<layer id="1064" name="Constant_13471" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1065" name="/Gather_18" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_18_output_0" />
			</output>
		</layer>
		<layer id="1066" name="Constant_559" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_389">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1067" name="/Unsqueeze_14" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_14_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1068" name="/Shape_7" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_7_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1069" name="/Constant_94" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_94_output_0" />
			</output>
		</layer>
		<layer id="1070" name="Constant_13475" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1071" name="/Gather_19" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_19_output_0" />
			</output>
		</layer>
		<layer id="1072" name="Constant_561" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_391">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1073" name="/Unsqueeze_15" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_15_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1074" name="/Constant_95" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_95_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1075" name="/Constant_96" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_96_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1076" name="/Concat_12" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/Concat_12_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1077" name="/Reshape_22" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/Reshape_22_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1078" name="/Constant_91" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="992" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_91_output_0" />
			</output>
		</layer>
		<layer id="1079" name="/Constant_90" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_90_output_0" />
			</output>
		</layer>
		<layer id="1080" name="/Sub_8" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Sub_8_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1081" name="Maximum_13457" type="Maximum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1082" name="/Clip_5" type="Minimum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Clip_5_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1083" name="/Add_5" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Add_5_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1084" name="/Constant_92" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_92_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1085" name="/Reshape_20" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Reshape_20_output_0">
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1086" name="Constant_13462" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1087" name="/Gather_17" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>108</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
				</port>
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/Gather_17_output_0">
					<dim>-1</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1088" name="Constant_382" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_169">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1089" name="/Unsqueeze_3" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_3_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1090" name="/Constant_37" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="512" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_37_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1091" name="/Constant_38" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1000" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_38_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1092" name="/Constant_39" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1008" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_39_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1093" name="/Concat_3" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/Concat_3_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1094" name="/Reshape_21" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Reshape_21_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1095" name="/Constant_84" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_84_output_0" />
			</output>
		</layer>
		<layer id="1096" name="/Mul_6" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/Mul_6_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1097" name="/Less_2" type="Less" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/Less_2_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1098" name="/And_4" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/And_4_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1099" name="/Shape_8" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_8_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1100" name="/Constant_97" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_97_output_0" />
			</output>
		</layer>
		<layer id="1101" name="Constant_13487" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1102" name="/Gather_20" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_20_output_0" />
			</output>
		</layer>
		<layer id="1103" name="Constant_573" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_405">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1104" name="/Unsqueeze_16" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_16_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1105" name="/Shape_9" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_9_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1106" name="/Constant_98" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_98_output_0" />
			</output>
		</layer>
		<layer id="1107" name="Constant_13491" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1108" name="/Gather_21" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_21_output_0" />
			</output>
		</layer>
		<layer id="1109" name="Constant_575" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_407">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1110" name="/Unsqueeze_17" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_17_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1111" name="/Constant_99" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_99_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1112" name="/Constant_100" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_100_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1113" name="/Concat_13" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/Concat_13_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1114" name="/Reshape_23" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/Reshape_23_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1115" name="/Constant_87" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="992" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_87_output_0" />
			</output>
		</layer>
		<layer id="1116" name="/Constant_86" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_86_output_0" />
			</output>
		</layer>
		<layer id="1117" name="/Sub_6" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Sub_6_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1118" name="Maximum_13444" type="Maximum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1119" name="/Clip_4" type="Minimum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Clip_4_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1120" name="/Add_4" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Add_4_output_0">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1121" name="/Constant_88" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_88_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1122" name="/Reshape_18" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Reshape_18_output_0">
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1123" name="Constant_13449" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1124" name="/Gather_16" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>108</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
				</port>
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/Gather_16_output_0">
					<dim>-1</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1125" name="Constant_376" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_160">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1126" name="/Unsqueeze_2" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_2_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1127" name="/Constant_34" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="512" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_34_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1128" name="/Constant_35" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1000" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_35_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1129" name="/Constant_36" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1008" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_36_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1130" name="/Concat_2" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/Concat_2_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1131" name="/Reshape_19" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Reshape_19_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1132" name="/Constant_101" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="104" size="4" />
			<output>
				<port id="0" precision="FP32" names="/Constant_101_output_0" />
			</output>
		</layer>
		<layer id="1133" name="/Where_4" type="Select" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="2" precision="FP32" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/Where_4_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1134" name="/Where_5" type="Select" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="FP32" names="/Where_5_output_0">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1135" name="Constant_13504" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="936" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1136" name="/Transpose_3" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>18</dim>
					<dim>10</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Transpose_3_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1137" name="/Cast_1" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Cast_1_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1138" name="/Add_8" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Add_8_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1139" name="Constant_15963" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="444584" size="16" />
			<output>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1140" name="/Flatten_1" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Flatten_1_output_0">
					<dim>-1</dim>
					<dim>11520</dim>
				</port>
			</output>
		</layer>
		<layer id="1141" name="/Cast_4" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>11520</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Cast_4_output_0">
					<dim>-1</dim>
					<dim>11520</dim>
				</port>
			</output>
		</layer>
		<layer id="1142" name="/Cast_4/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="444600" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1143" name="/Cast_4/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="444604" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1144" name="/Cast_4/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="444600" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1145" name="/Cast_4/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="444604" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1146" name="/Cast_4/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>11520</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>11520</dim>
				</port>
			</output>
		</layer>
		<layer id="1147" name="/MatMul_1" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>11520</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/MatMul_1_output_0">
					<dim>6</dim>
					<dim>11520</dim>
				</port>
			</output>
		</layer>
		<layer id="1148" name="/Constant_119" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_119_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1149" name="/Constant_120" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="444608" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_120_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1150" name="/Shape_16" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_16_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1151" name="/Constant_116" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_116_output_0" />
			</output>
		</layer>
		<layer id="1152" name="Constant_15969" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1153" name="/Gather_28" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_28_output_0" />
			</output>
		</layer>
		<layer id="1154" name="Constant_1174" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_1072">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1155" name="/Unsqueeze_27" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_27_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1156" name="/Shape_17" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_17_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1157" name="/Constant_117" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_117_output_0" />
			</output>
		</layer>
		<layer id="1158" name="Constant_15973" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1159" name="/Gather_29" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_29_output_0" />
			</output>
		</layer>
		<layer id="1160" name="Constant_1176" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_1074">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1161" name="/Unsqueeze_28" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_28_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1162" name="/Shape_18" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_18_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1163" name="/Constant_118" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="520" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_118_output_0" />
			</output>
		</layer>
		<layer id="1164" name="Constant_15977" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1165" name="/Gather_30" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_30_output_0" />
			</output>
		</layer>
		<layer id="1166" name="Constant_1178" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_1076">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1167" name="/Unsqueeze_29" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_29_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1168" name="/Concat_18" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/Concat_18_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1169" name="/Reshape_29" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>11520</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Reshape_29_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1170" name="filled_1" type="Select" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="FP32" names="filled_1">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1171" name="/MatMul/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="104" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1172" name="/MatMul/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1173" name="/MatMul/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="104" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1174" name="/MatMul/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1175" name="/MatMul/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>6</dim>
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1176" name="ConvolutionBackpropData_15891/fq_input_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="444616" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1177" name="ConvolutionBackpropData_15891/fq_input_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="444620" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1178" name="ConvolutionBackpropData_15891/fq_input_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="444616" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1179" name="ConvolutionBackpropData_15891/fq_input_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="444620" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1180" name="ConvolutionBackpropData_15891/fq_input_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>-1</dim>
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
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</output>
		</layer>
		<layer id="1181" name="Constant_102766" type="Const" version="opset1">
			<data element_type="i8" shape="64, 64, 2, 2" offset="444624" size="16384" />
			<output>
				<port id="0" precision="I8">
					<dim>64</dim>
					<dim>64</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1182" name="Convert_102767" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>64</dim>
					<dim>64</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>64</dim>
					<dim>64</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1183" name="Constant_102768" type="Const" version="opset1">
			<data element_type="f32" shape="1, 64, 1, 1" offset="461008" size="256" />
			<output>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1184" name="ConvolutionBackpropData_15891/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>64</dim>
					<dim>64</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>64</dim>
					<dim>64</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1185" name="ConvolutionBackpropData_15891" type="ConvolutionBackpropData" version="opset1">
			<data strides="2, 2" dilations="1, 1" pads_begin="0, 0" pads_end="0, 0" auto_pad="explicit" output_padding="0, 0" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>-1</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>64</dim>
					<dim>64</dim>
					<dim>2</dim>
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1186" name="mmr.upsamplers.0.0.bias" type="Const" version="opset1">
			<data element_type="f32" shape="64" offset="461264" size="256" />
			<output>
				<port id="0" precision="FP32" names="mmr.upsamplers.0.0.bias">
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1187" name="Constant_15892" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="461520" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1188" name="Reshape_15893" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1189" name="/upsamplers.0/upsamplers.0.0/ConvTranspose" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/upsamplers.0/upsamplers.0.0/ConvTranspose_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1190" name="/upsamplers.0/upsamplers.0.1/Constant" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="160384" size="4" />
			<output>
				<port id="0" precision="FP32" names="/upsamplers.0/upsamplers.0.1/Constant_output_0" />
			</output>
		</layer>
		<layer id="1191" name="/upsamplers.0/upsamplers.0.1/Div" type="Divide" version="opset1">
			<data auto_broadcast="numpy" m_pythondiv="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/upsamplers.0/upsamplers.0.1/Div_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1192" name="/upsamplers.0/upsamplers.0.1/Erf" type="Erf" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/upsamplers.0/upsamplers.0.1/Erf_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1193" name="/upsamplers.0/upsamplers.0.1/Constant_1" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="108" size="4" />
			<output>
				<port id="0" precision="FP32" names="/upsamplers.0/upsamplers.0.1/Constant_1_output_0" />
			</output>
		</layer>
		<layer id="1194" name="/upsamplers.0/upsamplers.0.1/Add" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/upsamplers.0/upsamplers.0.1/Add_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1195" name="/upsamplers.0/upsamplers.0.1/Mul" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/upsamplers.0/upsamplers.0.1/Mul_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1196" name="/upsamplers.0/upsamplers.0.1/Constant_2" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="160388" size="4" />
			<output>
				<port id="0" precision="FP32" names="/upsamplers.0/upsamplers.0.1/Constant_2_output_0" />
			</output>
		</layer>
		<layer id="1197" name="/upsamplers.0/upsamplers.0.1/Mul_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="FP32" />
			</input>
			<output>
				<port id="2" precision="FP32" names="/upsamplers.0/upsamplers.0.1/Mul_1_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1198" name="/upsamplers.0/upsamplers.0.1/Mul_1/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="461552" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1199" name="/upsamplers.0/upsamplers.0.1/Mul_1/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="461556" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1200" name="/upsamplers.0/upsamplers.0.1/Mul_1/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="461552" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1201" name="/upsamplers.0/upsamplers.0.1/Mul_1/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="461556" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1202" name="/upsamplers.0/upsamplers.0.1/Mul_1/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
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
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1203" name="Constant_102770" type="Const" version="opset1">
			<data element_type="i8" shape="64, 64, 3, 3" offset="461560" size="36864" />
			<output>
				<port id="0" precision="I8">
					<dim>64</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1204" name="Convert_102771" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="I8">
					<dim>64</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32">
					<dim>64</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1205" name="Constant_102772" type="Const" version="opset1">
			<data element_type="f32" shape="64, 1, 1, 1" offset="498424" size="256" />
			<output>
				<port id="0" precision="FP32">
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1206" name="/upsamplers.0/upsamplers.0.2/Conv/WithoutBiases/fq_weights_1" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>64</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>64</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1207" name="/upsamplers.0/upsamplers.0.2/Conv/WithoutBiases" type="Convolution" version="opset1">
			<data strides="1, 1" dilations="1, 1" pads_begin="1, 1" pads_end="1, 1" auto_pad="explicit" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>64</dim>
					<dim>64</dim>
					<dim>3</dim>
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1208" name="mmr.upsamplers.0.2.bias" type="Const" version="opset1">
			<data element_type="f32" shape="64" offset="498680" size="256" />
			<output>
				<port id="0" precision="FP32" names="mmr.upsamplers.0.2.bias">
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1209" name="Constant_15908" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1210" name="ShapeOf_15914" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>64</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1211" name="ShapeOf_15906" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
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
		<layer id="1212" name="ShapeOf_15907" type="ShapeOf" version="opset3">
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
		<layer id="1213" name="Constant_15909" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="536" size="8" />
			<output>
				<port id="0" precision="I64">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1214" name="Subtract_15910" type="Subtract" version="opset1">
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
		<layer id="1215" name="Broadcast_15911" type="Broadcast" version="opset3">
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
		<layer id="1216" name="Concat_15915" type="Concat" version="opset1">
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
		<layer id="1217" name="Reshape_15916" type="Reshape" version="opset1">
			<data special_zero="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1218" name="/upsamplers.0/upsamplers.0.2/Conv" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>64</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/upsamplers.0/upsamplers.0.2/Conv_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1219" name="/Constant_56" type="Const" version="opset1">
			<data element_type="i64" shape="1, 36" offset="498936" size="288" />
			<output>
				<port id="0" precision="I64" names="/Constant_56_output_0">
					<dim>1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1220" name="/Constant_71" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="499224" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_71_output_0" />
			</output>
		</layer>
		<layer id="1221" name="/Constant_58" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_58_output_0" />
			</output>
		</layer>
		<layer id="1222" name="/Mul_3" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/Mul_3_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1223" name="/Sub_4" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Sub_4_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1224" name="/GreaterOrEqual_1" type="GreaterEqual" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/GreaterOrEqual_1_output_0">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1225" name="/And_3" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/And_3_output_0">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1226" name="/Shape_2" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_2_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1227" name="/Constant_75" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_75_output_0" />
			</output>
		</layer>
		<layer id="1228" name="Constant_13402" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1229" name="/Gather_12" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_12_output_0" />
			</output>
		</layer>
		<layer id="1230" name="Constant_499" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_325">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1231" name="/Unsqueeze_10" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_10_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1232" name="/Shape_3" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_3_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1233" name="/Constant_76" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_76_output_0" />
			</output>
		</layer>
		<layer id="1234" name="Constant_13406" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1235" name="/Gather_13" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_13_output_0" />
			</output>
		</layer>
		<layer id="1236" name="Constant_501" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_327">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1237" name="/Unsqueeze_11" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_11_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1238" name="/Constant_77" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_77_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1239" name="/Constant_78" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_78_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1240" name="/Concat_10" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/Concat_10_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1241" name="/Reshape_16" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/Reshape_16_output_0">
					<dim>-1</dim>
					<dim>36</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1242" name="Constant_13344" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1243" name="/Gather_9" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/Gather_9_output_0">
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1244" name="Constant_13346" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="936" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1245" name="/Transpose_1" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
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
				<port id="2" precision="FP32" names="/Transpose_1_output_0">
					<dim>6</dim>
					<dim>36</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1246" name="/Constant_55" type="Const" version="opset1">
			<data element_type="i64" shape="3" offset="499232" size="24" />
			<output>
				<port id="0" precision="I64" names="/Constant_55_output_0">
					<dim>3</dim>
				</port>
			</output>
		</layer>
		<layer id="1247" name="/Reshape_11" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>36</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>3</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Reshape_11_output_0">
					<dim>216</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1248" name="/Constant_70" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="499224" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_70_output_0" />
			</output>
		</layer>
		<layer id="1249" name="/Mul_5" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/Mul_5_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1250" name="/Constant_73" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="499256" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_73_output_0" />
			</output>
		</layer>
		<layer id="1251" name="/Constant_72" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_72_output_0" />
			</output>
		</layer>
		<layer id="1252" name="/Sub_5" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Sub_5_output_0">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1253" name="Maximum_13388" type="Maximum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1254" name="/Clip_3" type="Minimum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Clip_3_output_0">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1255" name="/Add_3" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Add_3_output_0">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1256" name="/Constant_74" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_74_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1257" name="/Reshape_14" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Reshape_14_output_0">
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1258" name="Constant_13393" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1259" name="/Gather_11" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>216</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
				</port>
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/Gather_11_output_0">
					<dim>-1</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1260" name="Constant_469" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_292">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1261" name="/Unsqueeze_9" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_9_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1262" name="/Constant_67" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="499224" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_67_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1263" name="/Constant_68" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="499264" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_68_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1264" name="/Constant_69" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1008" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_69_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1265" name="/Concat_9" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/Concat_9_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1266" name="/Reshape_15" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Reshape_15_output_0">
					<dim>-1</dim>
					<dim>36</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1267" name="/Constant_57" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_57_output_0" />
			</output>
		</layer>
		<layer id="1268" name="/Mul_2" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/Mul_2_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1269" name="/Less_1" type="Less" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/Less_1_output_0">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1270" name="/And_2" type="LogicalAnd" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="BOOL">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/And_2_output_0">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1271" name="/Shape_4" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_4_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1272" name="/Constant_79" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_79_output_0" />
			</output>
		</layer>
		<layer id="1273" name="Constant_13418" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1274" name="/Gather_14" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_14_output_0" />
			</output>
		</layer>
		<layer id="1275" name="Constant_513" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_341">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1276" name="/Unsqueeze_12" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_12_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1277" name="/Shape_5" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_5_output_0">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1278" name="/Constant_80" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_80_output_0" />
			</output>
		</layer>
		<layer id="1279" name="Constant_13422" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1280" name="/Gather_15" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_15_output_0" />
			</output>
		</layer>
		<layer id="1281" name="Constant_515" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_343">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1282" name="/Unsqueeze_13" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_13_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1283" name="/Constant_81" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_81_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1284" name="/Constant_82" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_82_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1285" name="/Concat_11" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/Concat_11_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1286" name="/Reshape_17" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="BOOL" names="/Reshape_17_output_0">
					<dim>-1</dim>
					<dim>36</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1287" name="/Constant_59" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="499224" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_59_output_0" />
			</output>
		</layer>
		<layer id="1288" name="/Mul_4" type="Multiply" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64" />
			</input>
			<output>
				<port id="2" precision="I64" names="/Mul_4_output_0">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1289" name="/Constant_62" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="499256" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_62_output_0" />
			</output>
		</layer>
		<layer id="1290" name="/Constant_61" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_61_output_0" />
			</output>
		</layer>
		<layer id="1291" name="/Constant_60" type="Const" version="opset1">
			<data element_type="i64" shape="1, 36" offset="499272" size="288" />
			<output>
				<port id="0" precision="I64" names="/Constant_60_output_0">
					<dim>1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1292" name="/Sub_3" type="Subtract" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>1</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Sub_3_output_0">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1293" name="Maximum_13361" type="Maximum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1294" name="/Clip_2" type="Minimum" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Clip_2_output_0">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1295" name="/Add_2" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Add_2_output_0">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1296" name="/Constant_63" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="544" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_63_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1297" name="/Reshape_12" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="I64">
					<dim>-1</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Reshape_12_output_0">
					<dim>-1</dim>
				</port>
			</output>
		</layer>
		<layer id="1298" name="Constant_13366" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1299" name="/Gather_10" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="FP32">
					<dim>216</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>-1</dim>
				</port>
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/Gather_10_output_0">
					<dim>-1</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1300" name="Constant_463" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_283">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1301" name="/Unsqueeze_8" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_8_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1302" name="/Constant_64" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="499224" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_64_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1303" name="/Constant_65" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="499264" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_65_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1304" name="/Constant_66" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="1008" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_66_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1305" name="/Concat_8" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="4" precision="I64" names="/Concat_8_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1306" name="/Reshape_13" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Reshape_13_output_0">
					<dim>-1</dim>
					<dim>36</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1307" name="/Constant_83" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="104" size="4" />
			<output>
				<port id="0" precision="FP32" names="/Constant_83_output_0" />
			</output>
		</layer>
		<layer id="1308" name="/Where_2" type="Select" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>36</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>36</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
				<port id="2" precision="FP32" />
			</input>
			<output>
				<port id="3" precision="FP32" names="/Where_2_output_0">
					<dim>-1</dim>
					<dim>36</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1309" name="/Where_3" type="Select" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>-1</dim>
					<dim>36</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>36</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
				<port id="2" precision="FP32">
					<dim>-1</dim>
					<dim>36</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="FP32" names="/Where_3_output_0">
					<dim>-1</dim>
					<dim>36</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
			</output>
		</layer>
		<layer id="1310" name="Constant_13435" type="Const" version="opset1">
			<data element_type="i64" shape="4" offset="936" size="32" />
			<output>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1311" name="/Transpose_2" type="Transpose" version="opset1">
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>36</dim>
					<dim>20</dim>
					<dim>64</dim>
				</port>
				<port id="1" precision="I64">
					<dim>4</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Transpose_2_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1312" name="/Cast" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Cast_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1313" name="/Add_7" type="Add" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Add_7_output_0">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1314" name="Constant_15936" type="Const" version="opset1">
			<data element_type="i64" shape="2" offset="444584" size="16" />
			<output>
				<port id="0" precision="I64">
					<dim>2</dim>
				</port>
			</output>
		</layer>
		<layer id="1315" name="/Flatten" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="1" precision="I64">
					<dim>2</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Flatten_output_0">
					<dim>-1</dim>
					<dim>46080</dim>
				</port>
			</output>
		</layer>
		<layer id="1316" name="/Cast_3" type="Convert" version="opset1">
			<data destination_type="f32" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>46080</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="FP32" names="/Cast_3_output_0">
					<dim>-1</dim>
					<dim>46080</dim>
				</port>
			</output>
		</layer>
		<layer id="1317" name="/Cast_3/fq_output_0/input_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="499560" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1318" name="/Cast_3/fq_output_0/input_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="499564" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1319" name="/Cast_3/fq_output_0/output_low" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="499560" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1320" name="/Cast_3/fq_output_0/output_high" type="Const" version="opset1">
			<data element_type="f32" shape="" offset="499564" size="4" />
			<output>
				<port id="0" precision="FP32" />
			</output>
		</layer>
		<layer id="1321" name="/Cast_3/fq_output_0" type="FakeQuantize" version="opset1">
			<data levels="256" auto_broadcast="numpy" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>46080</dim>
				</port>
				<port id="1" precision="FP32" />
				<port id="2" precision="FP32" />
				<port id="3" precision="FP32" />
				<port id="4" precision="FP32" />
			</input>
			<output>
				<port id="5" precision="FP32">
					<dim>-1</dim>
					<dim>46080</dim>
				</port>
			</output>
		</layer>
		<layer id="1322" name="/MatMul" type="MatMul" version="opset1">
			<data transpose_a="false" transpose_b="false" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>-1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>-1</dim>
					<dim>46080</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/MatMul_output_0">
					<dim>6</dim>
					<dim>46080</dim>
				</port>
			</output>
		</layer>
		<layer id="1323" name="/Constant_114" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_114_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1324" name="/Constant_115" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="444608" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_115_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1325" name="/Shape_13" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_13_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1326" name="/Constant_111" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="0" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_111_output_0" />
			</output>
		</layer>
		<layer id="1327" name="Constant_15942" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1328" name="/Gather_25" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_25_output_0" />
			</output>
		</layer>
		<layer id="1329" name="Constant_1151" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_1047">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1330" name="/Unsqueeze_24" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_24_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1331" name="/Shape_14" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_14_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1332" name="/Constant_112" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="536" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_112_output_0" />
			</output>
		</layer>
		<layer id="1333" name="Constant_15946" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1334" name="/Gather_26" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_26_output_0" />
			</output>
		</layer>
		<layer id="1335" name="Constant_1153" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_1049">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1336" name="/Unsqueeze_25" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_25_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1337" name="/Shape_15" type="ShapeOf" version="opset3">
			<data output_type="i64" />
			<input>
				<port id="0" precision="FP32">
					<dim>-1</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="1" precision="I64" names="/Shape_15_output_0">
					<dim>4</dim>
				</port>
			</output>
		</layer>
		<layer id="1338" name="/Constant_113" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="520" size="8" />
			<output>
				<port id="0" precision="I64" names="/Constant_113_output_0" />
			</output>
		</layer>
		<layer id="1339" name="Constant_15950" type="Const" version="opset1">
			<data element_type="i64" shape="" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" />
			</output>
		</layer>
		<layer id="1340" name="/Gather_27" type="Gather" version="opset8">
			<data batch_dims="0" />
			<input>
				<port id="0" precision="I64">
					<dim>4</dim>
				</port>
				<port id="1" precision="I64" />
				<port id="2" precision="I64" />
			</input>
			<output>
				<port id="3" precision="I64" names="/Gather_27_output_0" />
			</output>
		</layer>
		<layer id="1341" name="Constant_1155" type="Const" version="opset1">
			<data element_type="i64" shape="1" offset="8" size="8" />
			<output>
				<port id="0" precision="I64" names="onnx::Unsqueeze_1051">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1342" name="/Unsqueeze_26" type="Unsqueeze" version="opset1">
			<input>
				<port id="0" precision="I64" />
				<port id="1" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="I64" names="/Unsqueeze_26_output_0">
					<dim>1</dim>
				</port>
			</output>
		</layer>
		<layer id="1343" name="/Concat_17" type="Concat" version="opset1">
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
				<port id="3" precision="I64">
					<dim>1</dim>
				</port>
				<port id="4" precision="I64">
					<dim>1</dim>
				</port>
			</input>
			<output>
				<port id="5" precision="I64" names="/Concat_17_output_0">
					<dim>5</dim>
				</port>
			</output>
		</layer>
		<layer id="1344" name="/Reshape_28" type="Reshape" version="opset1">
			<data special_zero="true" />
			<input>
				<port id="0" precision="FP32">
					<dim>6</dim>
					<dim>46080</dim>
				</port>
				<port id="1" precision="I64">
					<dim>5</dim>
				</port>
			</input>
			<output>
				<port id="2" precision="FP32" names="/Reshape_28_output_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1345" name="filled_0" type="Select" version="opset1">
			<data auto_broadcast="numpy" />
			<input>
				<port id="0" precision="BOOL">
					<dim>1</dim>
					<dim>6</dim>
					<dim>1</dim>
					<dim>1</dim>
					<dim>1</dim>
				</port>
				<port id="1" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
				<port id="2" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</input>
			<output>
				<port id="3" precision="FP32" names="filled_0">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</output>
		</layer>
		<layer id="1346" name="filled_0/sink_port_0" type="Result" version="opset1" output_names="filled_0">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>20</dim>
					<dim>36</dim>
				</port>
			</input>
		</layer>
		<layer id="1347" name="filled_1/sink_port_0" type="Result" version="opset1" output_names="filled_1">
			<input>
				<port id="0" precision="FP32">
					<dim>1</dim>
					<dim>6</dim>
					<dim>64</dim>
					<dim>10</dim>
					<dim>18</dim>
				</port>
			</input>
		</layer>
	</layers>
	<edges>
		<edge from-layer="0" from-port="0" to-layer="1345" to-port="2" />
		<edge from-layer="0" from-port="0" to-layer="1243" to-port="0" />
		<edge from-layer="1" from-port="0" to-layer="71" to-port="0" />
		<edge from-layer="1" from-port="0" to-layer="1170" to-port="2" />
		<edge from-layer="2" from-port="0" to-layer="42" to-port="0" />
		<edge from-layer="3" from-port="0" to-layer="32" to-port="0" />
		<edge from-layer="4" from-port="0" to-layer="6" to-port="0" />
		<edge from-layer="4" from-port="0" to-layer="13" to-port="0" />
		<edge from-layer="4" from-port="0" to-layer="32" to-port="1" />
		<edge from-layer="5" from-port="0" to-layer="12" to-port="0" />
		<edge from-layer="6" from-port="1" to-layer="9" to-port="0" />
		<edge from-layer="7" from-port="0" to-layer="9" to-port="1" />
		<edge from-layer="8" from-port="0" to-layer="9" to-port="2" />
		<edge from-layer="9" from-port="3" to-layer="128" to-port="0" />
		<edge from-layer="9" from-port="3" to-layer="11" to-port="0" />
		<edge from-layer="9" from-port="3" to-layer="63" to-port="0" />
		<edge from-layer="10" from-port="0" to-layer="11" to-port="1" />
		<edge from-layer="11" from-port="2" to-layer="12" to-port="1" />
		<edge from-layer="12" from-port="2" to-layer="13" to-port="1" />
		<edge from-layer="13" from-port="2" to-layer="15" to-port="0" />
		<edge from-layer="14" from-port="0" to-layer="15" to-port="1" />
		<edge from-layer="15" from-port="2" to-layer="16" to-port="0" />
		<edge from-layer="16" from-port="1" to-layer="1175" to-port="0" />
		<edge from-layer="16" from-port="1" to-layer="27" to-port="0" />
		<edge from-layer="16" from-port="1" to-layer="18" to-port="0" />
		<edge from-layer="17" from-port="0" to-layer="18" to-port="1" />
		<edge from-layer="18" from-port="2" to-layer="20" to-port="0" />
		<edge from-layer="19" from-port="0" to-layer="20" to-port="1" />
		<edge from-layer="20" from-port="2" to-layer="22" to-port="0" />
		<edge from-layer="21" from-port="0" to-layer="22" to-port="1" />
		<edge from-layer="22" from-port="2" to-layer="1345" to-port="0" />
		<edge from-layer="22" from-port="2" to-layer="1170" to-port="0" />
		<edge from-layer="23" from-port="0" to-layer="27" to-port="1" />
		<edge from-layer="24" from-port="0" to-layer="27" to-port="2" />
		<edge from-layer="25" from-port="0" to-layer="27" to-port="3" />
		<edge from-layer="26" from-port="0" to-layer="27" to-port="4" />
		<edge from-layer="27" from-port="5" to-layer="1147" to-port="0" />
		<edge from-layer="28" from-port="0" to-layer="1044" to-port="0" />
		<edge from-layer="29" from-port="0" to-layer="111" to-port="0" />
		<edge from-layer="29" from-port="0" to-layer="80" to-port="0" />
		<edge from-layer="29" from-port="0" to-layer="39" to-port="0" />
		<edge from-layer="29" from-port="0" to-layer="1060" to-port="0" />
		<edge from-layer="29" from-port="0" to-layer="1080" to-port="0" />
		<edge from-layer="29" from-port="0" to-layer="1097" to-port="0" />
		<edge from-layer="30" from-port="0" to-layer="38" to-port="0" />
		<edge from-layer="31" from-port="0" to-layer="32" to-port="2" />
		<edge from-layer="32" from-port="3" to-layer="116" to-port="0" />
		<edge from-layer="32" from-port="3" to-layer="52" to-port="0" />
		<edge from-layer="32" from-port="3" to-layer="47" to-port="0" />
		<edge from-layer="32" from-port="3" to-layer="110" to-port="0" />
		<edge from-layer="32" from-port="3" to-layer="37" to-port="0" />
		<edge from-layer="33" from-port="0" to-layer="37" to-port="1" />
		<edge from-layer="34" from-port="0" to-layer="37" to-port="2" />
		<edge from-layer="35" from-port="0" to-layer="37" to-port="3" />
		<edge from-layer="36" from-port="0" to-layer="37" to-port="4" />
		<edge from-layer="37" from-port="5" to-layer="1058" to-port="0" />
		<edge from-layer="37" from-port="5" to-layer="1222" to-port="0" />
		<edge from-layer="37" from-port="5" to-layer="38" to-port="1" />
		<edge from-layer="38" from-port="2" to-layer="39" to-port="1" />
		<edge from-layer="38" from-port="2" to-layer="80" to-port="1" />
		<edge from-layer="39" from-port="2" to-layer="61" to-port="0" />
		<edge from-layer="40" from-port="0" to-layer="258" to-port="1" />
		<edge from-layer="40" from-port="0" to-layer="538" to-port="1" />
		<edge from-layer="40" from-port="0" to-layer="1243" to-port="1" />
		<edge from-layer="40" from-port="0" to-layer="71" to-port="1" />
		<edge from-layer="40" from-port="0" to-layer="816" to-port="1" />
		<edge from-layer="40" from-port="0" to-layer="42" to-port="1" />
		<edge from-layer="41" from-port="0" to-layer="42" to-port="2" />
		<edge from-layer="42" from-port="3" to-layer="120" to-port="0" />
		<edge from-layer="42" from-port="3" to-layer="51" to-port="0" />
		<edge from-layer="43" from-port="0" to-layer="47" to-port="1" />
		<edge from-layer="44" from-port="0" to-layer="47" to-port="2" />
		<edge from-layer="45" from-port="0" to-layer="47" to-port="3" />
		<edge from-layer="46" from-port="0" to-layer="47" to-port="4" />
		<edge from-layer="47" from-port="5" to-layer="1249" to-port="0" />
		<edge from-layer="47" from-port="5" to-layer="49" to-port="0" />
		<edge from-layer="47" from-port="5" to-layer="77" to-port="0" />
		<edge from-layer="48" from-port="0" to-layer="49" to-port="1" />
		<edge from-layer="49" from-port="2" to-layer="51" to-port="1" />
		<edge from-layer="50" from-port="0" to-layer="51" to-port="2" />
		<edge from-layer="51" from-port="3" to-layer="60" to-port="0" />
		<edge from-layer="52" from-port="1" to-layer="55" to-port="0" />
		<edge from-layer="53" from-port="0" to-layer="55" to-port="1" />
		<edge from-layer="54" from-port="0" to-layer="55" to-port="2" />
		<edge from-layer="55" from-port="3" to-layer="1261" to-port="0" />
		<edge from-layer="55" from-port="3" to-layer="1126" to-port="0" />
		<edge from-layer="55" from-port="3" to-layer="1301" to-port="0" />
		<edge from-layer="55" from-port="3" to-layer="1089" to-port="0" />
		<edge from-layer="55" from-port="3" to-layer="122" to-port="0" />
		<edge from-layer="55" from-port="3" to-layer="57" to-port="0" />
		<edge from-layer="55" from-port="3" to-layer="89" to-port="0" />
		<edge from-layer="55" from-port="3" to-layer="149" to-port="0" />
		<edge from-layer="56" from-port="0" to-layer="57" to-port="1" />
		<edge from-layer="57" from-port="2" to-layer="59" to-port="0" />
		<edge from-layer="58" from-port="0" to-layer="59" to-port="1" />
		<edge from-layer="59" from-port="2" to-layer="60" to-port="1" />
		<edge from-layer="60" from-port="2" to-layer="1061" to-port="1" />
		<edge from-layer="60" from-port="2" to-layer="1225" to-port="1" />
		<edge from-layer="60" from-port="2" to-layer="61" to-port="1" />
		<edge from-layer="61" from-port="2" to-layer="68" to-port="0" />
		<edge from-layer="62" from-port="0" to-layer="63" to-port="1" />
		<edge from-layer="63" from-port="2" to-layer="67" to-port="0" />
		<edge from-layer="64" from-port="0" to-layer="67" to-port="1" />
		<edge from-layer="65" from-port="0" to-layer="67" to-port="2" />
		<edge from-layer="66" from-port="0" to-layer="67" to-port="3" />
		<edge from-layer="67" from-port="4" to-layer="68" to-port="1" />
		<edge from-layer="68" from-port="2" to-layer="164" to-port="0" />
		<edge from-layer="69" from-port="0" to-layer="105" to-port="0" />
		<edge from-layer="70" from-port="0" to-layer="71" to-port="2" />
		<edge from-layer="71" from-port="3" to-layer="73" to-port="0" />
		<edge from-layer="72" from-port="0" to-layer="73" to-port="1" />
		<edge from-layer="73" from-port="2" to-layer="75" to-port="0" />
		<edge from-layer="74" from-port="0" to-layer="75" to-port="1" />
		<edge from-layer="75" from-port="2" to-layer="147" to-port="0" />
		<edge from-layer="75" from-port="2" to-layer="1124" to-port="0" />
		<edge from-layer="75" from-port="2" to-layer="1087" to-port="0" />
		<edge from-layer="75" from-port="2" to-layer="87" to-port="0" />
		<edge from-layer="76" from-port="0" to-layer="77" to-port="1" />
		<edge from-layer="77" from-port="2" to-layer="83" to-port="0" />
		<edge from-layer="77" from-port="2" to-layer="1083" to-port="0" />
		<edge from-layer="78" from-port="0" to-layer="82" to-port="0" />
		<edge from-layer="79" from-port="0" to-layer="81" to-port="0" />
		<edge from-layer="80" from-port="2" to-layer="81" to-port="1" />
		<edge from-layer="81" from-port="2" to-layer="82" to-port="1" />
		<edge from-layer="82" from-port="2" to-layer="83" to-port="1" />
		<edge from-layer="83" from-port="2" to-layer="85" to-port="0" />
		<edge from-layer="84" from-port="0" to-layer="85" to-port="1" />
		<edge from-layer="85" from-port="2" to-layer="87" to-port="1" />
		<edge from-layer="86" from-port="0" to-layer="87" to-port="2" />
		<edge from-layer="87" from-port="3" to-layer="94" to-port="0" />
		<edge from-layer="88" from-port="0" to-layer="89" to-port="1" />
		<edge from-layer="89" from-port="2" to-layer="93" to-port="0" />
		<edge from-layer="90" from-port="0" to-layer="93" to-port="1" />
		<edge from-layer="91" from-port="0" to-layer="93" to-port="2" />
		<edge from-layer="92" from-port="0" to-layer="93" to-port="3" />
		<edge from-layer="93" from-port="4" to-layer="94" to-port="1" />
		<edge from-layer="94" from-port="2" to-layer="99" to-port="0" />
		<edge from-layer="95" from-port="0" to-layer="99" to-port="1" />
		<edge from-layer="96" from-port="0" to-layer="99" to-port="2" />
		<edge from-layer="97" from-port="0" to-layer="99" to-port="3" />
		<edge from-layer="98" from-port="0" to-layer="99" to-port="4" />
		<edge from-layer="99" from-port="5" to-layer="104" to-port="0" />
		<edge from-layer="100" from-port="0" to-layer="101" to-port="0" />
		<edge from-layer="101" from-port="1" to-layer="103" to-port="0" />
		<edge from-layer="102" from-port="0" to-layer="103" to-port="1" />
		<edge from-layer="103" from-port="2" to-layer="160" to-port="1" />
		<edge from-layer="103" from-port="2" to-layer="104" to-port="1" />
		<edge from-layer="104" from-port="2" to-layer="105" to-port="1" />
		<edge from-layer="105" from-port="2" to-layer="164" to-port="1" />
		<edge from-layer="106" from-port="0" to-layer="110" to-port="1" />
		<edge from-layer="107" from-port="0" to-layer="110" to-port="2" />
		<edge from-layer="108" from-port="0" to-layer="110" to-port="3" />
		<edge from-layer="109" from-port="0" to-layer="110" to-port="4" />
		<edge from-layer="110" from-port="5" to-layer="1096" to-port="0" />
		<edge from-layer="110" from-port="5" to-layer="1268" to-port="0" />
		<edge from-layer="110" from-port="5" to-layer="111" to-port="1" />
		<edge from-layer="110" from-port="5" to-layer="140" to-port="1" />
		<edge from-layer="111" from-port="2" to-layer="126" to-port="0" />
		<edge from-layer="112" from-port="0" to-layer="116" to-port="1" />
		<edge from-layer="113" from-port="0" to-layer="116" to-port="2" />
		<edge from-layer="114" from-port="0" to-layer="116" to-port="3" />
		<edge from-layer="115" from-port="0" to-layer="116" to-port="4" />
		<edge from-layer="116" from-port="5" to-layer="1288" to-port="0" />
		<edge from-layer="116" from-port="5" to-layer="136" to-port="0" />
		<edge from-layer="116" from-port="5" to-layer="118" to-port="0" />
		<edge from-layer="117" from-port="0" to-layer="118" to-port="1" />
		<edge from-layer="118" from-port="2" to-layer="120" to-port="1" />
		<edge from-layer="119" from-port="0" to-layer="120" to-port="2" />
		<edge from-layer="120" from-port="3" to-layer="125" to-port="0" />
		<edge from-layer="121" from-port="0" to-layer="122" to-port="1" />
		<edge from-layer="122" from-port="2" to-layer="124" to-port="0" />
		<edge from-layer="123" from-port="0" to-layer="124" to-port="1" />
		<edge from-layer="124" from-port="2" to-layer="125" to-port="1" />
		<edge from-layer="125" from-port="2" to-layer="1098" to-port="1" />
		<edge from-layer="125" from-port="2" to-layer="126" to-port="1" />
		<edge from-layer="125" from-port="2" to-layer="1270" to-port="1" />
		<edge from-layer="126" from-port="2" to-layer="133" to-port="0" />
		<edge from-layer="127" from-port="0" to-layer="128" to-port="1" />
		<edge from-layer="128" from-port="2" to-layer="132" to-port="0" />
		<edge from-layer="129" from-port="0" to-layer="132" to-port="1" />
		<edge from-layer="130" from-port="0" to-layer="132" to-port="2" />
		<edge from-layer="131" from-port="0" to-layer="132" to-port="3" />
		<edge from-layer="132" from-port="4" to-layer="133" to-port="1" />
		<edge from-layer="133" from-port="2" to-layer="163" to-port="0" />
		<edge from-layer="134" from-port="0" to-layer="161" to-port="0" />
		<edge from-layer="135" from-port="0" to-layer="136" to-port="1" />
		<edge from-layer="136" from-port="2" to-layer="143" to-port="0" />
		<edge from-layer="136" from-port="2" to-layer="1120" to-port="0" />
		<edge from-layer="137" from-port="0" to-layer="142" to-port="0" />
		<edge from-layer="138" from-port="0" to-layer="141" to-port="0" />
		<edge from-layer="139" from-port="0" to-layer="140" to-port="0" />
		<edge from-layer="139" from-port="0" to-layer="1117" to-port="0" />
		<edge from-layer="140" from-port="2" to-layer="141" to-port="1" />
		<edge from-layer="141" from-port="2" to-layer="142" to-port="1" />
		<edge from-layer="142" from-port="2" to-layer="143" to-port="1" />
		<edge from-layer="143" from-port="2" to-layer="145" to-port="0" />
		<edge from-layer="144" from-port="0" to-layer="145" to-port="1" />
		<edge from-layer="145" from-port="2" to-layer="147" to-port="1" />
		<edge from-layer="146" from-port="0" to-layer="147" to-port="2" />
		<edge from-layer="147" from-port="3" to-layer="154" to-port="0" />
		<edge from-layer="148" from-port="0" to-layer="149" to-port="1" />
		<edge from-layer="149" from-port="2" to-layer="153" to-port="0" />
		<edge from-layer="150" from-port="0" to-layer="153" to-port="1" />
		<edge from-layer="151" from-port="0" to-layer="153" to-port="2" />
		<edge from-layer="152" from-port="0" to-layer="153" to-port="3" />
		<edge from-layer="153" from-port="4" to-layer="154" to-port="1" />
		<edge from-layer="154" from-port="2" to-layer="159" to-port="0" />
		<edge from-layer="155" from-port="0" to-layer="159" to-port="1" />
		<edge from-layer="156" from-port="0" to-layer="159" to-port="2" />
		<edge from-layer="157" from-port="0" to-layer="159" to-port="3" />
		<edge from-layer="158" from-port="0" to-layer="159" to-port="4" />
		<edge from-layer="159" from-port="5" to-layer="160" to-port="0" />
		<edge from-layer="160" from-port="2" to-layer="161" to-port="1" />
		<edge from-layer="161" from-port="2" to-layer="163" to-port="1" />
		<edge from-layer="162" from-port="0" to-layer="163" to-port="2" />
		<edge from-layer="163" from-port="3" to-layer="164" to-port="2" />
		<edge from-layer="164" from-port="3" to-layer="166" to-port="0" />
		<edge from-layer="165" from-port="0" to-layer="166" to-port="1" />
		<edge from-layer="166" from-port="2" to-layer="186" to-port="0" />
		<edge from-layer="166" from-port="2" to-layer="167" to-port="0" />
		<edge from-layer="166" from-port="2" to-layer="173" to-port="0" />
		<edge from-layer="166" from-port="2" to-layer="177" to-port="0" />
		<edge from-layer="167" from-port="1" to-layer="170" to-port="0" />
		<edge from-layer="168" from-port="0" to-layer="170" to-port="1" />
		<edge from-layer="169" from-port="0" to-layer="170" to-port="2" />
		<edge from-layer="170" from-port="3" to-layer="1048" to-port="0" />
		<edge from-layer="170" from-port="3" to-layer="172" to-port="0" />
		<edge from-layer="171" from-port="0" to-layer="172" to-port="1" />
		<edge from-layer="172" from-port="2" to-layer="185" to-port="0" />
		<edge from-layer="173" from-port="1" to-layer="176" to-port="0" />
		<edge from-layer="174" from-port="0" to-layer="176" to-port="1" />
		<edge from-layer="175" from-port="0" to-layer="176" to-port="2" />
		<edge from-layer="176" from-port="3" to-layer="1051" to-port="0" />
		<edge from-layer="176" from-port="3" to-layer="181" to-port="0" />
		<edge from-layer="177" from-port="1" to-layer="180" to-port="0" />
		<edge from-layer="178" from-port="0" to-layer="180" to-port="1" />
		<edge from-layer="179" from-port="0" to-layer="180" to-port="2" />
		<edge from-layer="180" from-port="3" to-layer="181" to-port="1" />
		<edge from-layer="180" from-port="3" to-layer="1053" to-port="0" />
		<edge from-layer="181" from-port="2" to-layer="183" to-port="0" />
		<edge from-layer="182" from-port="0" to-layer="183" to-port="1" />
		<edge from-layer="183" from-port="2" to-layer="185" to-port="1" />
		<edge from-layer="184" from-port="0" to-layer="185" to-port="2" />
		<edge from-layer="185" from-port="3" to-layer="186" to-port="1" />
		<edge from-layer="186" from-port="2" to-layer="188" to-port="0" />
		<edge from-layer="187" from-port="0" to-layer="188" to-port="1" />
		<edge from-layer="188" from-port="2" to-layer="424" to-port="0" />
		<edge from-layer="188" from-port="2" to-layer="195" to-port="0" />
		<edge from-layer="189" from-port="0" to-layer="423" to-port="0" />
		<edge from-layer="190" from-port="0" to-layer="212" to-port="0" />
		<edge from-layer="191" from-port="0" to-layer="194" to-port="0" />
		<edge from-layer="192" from-port="0" to-layer="194" to-port="1" />
		<edge from-layer="193" from-port="0" to-layer="194" to-port="2" />
		<edge from-layer="194" from-port="3" to-layer="195" to-port="1" />
		<edge from-layer="195" from-port="2" to-layer="197" to-port="0" />
		<edge from-layer="196" from-port="0" to-layer="197" to-port="1" />
		<edge from-layer="197" from-port="2" to-layer="199" to-port="0" />
		<edge from-layer="198" from-port="0" to-layer="199" to-port="1" />
		<edge from-layer="199" from-port="2" to-layer="201" to-port="0" />
		<edge from-layer="200" from-port="0" to-layer="201" to-port="1" />
		<edge from-layer="201" from-port="2" to-layer="206" to-port="0" />
		<edge from-layer="202" from-port="0" to-layer="206" to-port="1" />
		<edge from-layer="203" from-port="0" to-layer="206" to-port="2" />
		<edge from-layer="204" from-port="0" to-layer="206" to-port="3" />
		<edge from-layer="205" from-port="0" to-layer="206" to-port="4" />
		<edge from-layer="206" from-port="5" to-layer="273" to-port="0" />
		<edge from-layer="206" from-port="5" to-layer="259" to-port="0" />
		<edge from-layer="206" from-port="5" to-layer="265" to-port="0" />
		<edge from-layer="206" from-port="5" to-layer="226" to-port="0" />
		<edge from-layer="206" from-port="5" to-layer="211" to-port="0" />
		<edge from-layer="207" from-port="0" to-layer="208" to-port="0" />
		<edge from-layer="208" from-port="1" to-layer="210" to-port="0" />
		<edge from-layer="209" from-port="0" to-layer="210" to-port="1" />
		<edge from-layer="210" from-port="2" to-layer="211" to-port="1" />
		<edge from-layer="211" from-port="2" to-layer="212" to-port="1" />
		<edge from-layer="212" from-port="2" to-layer="250" to-port="0" />
		<edge from-layer="212" from-port="2" to-layer="213" to-port="0" />
		<edge from-layer="213" from-port="1" to-layer="224" to-port="0" />
		<edge from-layer="213" from-port="1" to-layer="248" to-port="0" />
		<edge from-layer="214" from-port="0" to-layer="224" to-port="1" />
		<edge from-layer="214" from-port="0" to-layer="221" to-port="0" />
		<edge from-layer="215" from-port="0" to-layer="217" to-port="0" />
		<edge from-layer="216" from-port="0" to-layer="217" to-port="1" />
		<edge from-layer="217" from-port="2" to-layer="219" to-port="0" />
		<edge from-layer="217" from-port="2" to-layer="240" to-port="0" />
		<edge from-layer="218" from-port="0" to-layer="219" to-port="1" />
		<edge from-layer="219" from-port="2" to-layer="224" to-port="2" />
		<edge from-layer="220" from-port="0" to-layer="222" to-port="0" />
		<edge from-layer="221" from-port="1" to-layer="222" to-port="1" />
		<edge from-layer="222" from-port="2" to-layer="224" to-port="3" />
		<edge from-layer="223" from-port="0" to-layer="224" to-port="4" />
		<edge from-layer="224" from-port="5" to-layer="249" to-port="0" />
		<edge from-layer="225" from-port="0" to-layer="238" to-port="0" />
		<edge from-layer="226" from-port="1" to-layer="233" to-port="0" />
		<edge from-layer="227" from-port="0" to-layer="233" to-port="1" />
		<edge from-layer="227" from-port="0" to-layer="230" to-port="0" />
		<edge from-layer="228" from-port="0" to-layer="233" to-port="2" />
		<edge from-layer="229" from-port="0" to-layer="231" to-port="0" />
		<edge from-layer="230" from-port="1" to-layer="231" to-port="1" />
		<edge from-layer="231" from-port="2" to-layer="233" to-port="3" />
		<edge from-layer="232" from-port="0" to-layer="233" to-port="4" />
		<edge from-layer="233" from-port="5" to-layer="235" to-port="0" />
		<edge from-layer="234" from-port="0" to-layer="235" to-port="1" />
		<edge from-layer="235" from-port="2" to-layer="237" to-port="0" />
		<edge from-layer="236" from-port="0" to-layer="237" to-port="1" />
		<edge from-layer="237" from-port="2" to-layer="238" to-port="1" />
		<edge from-layer="238" from-port="2" to-layer="249" to-port="1" />
		<edge from-layer="239" from-port="0" to-layer="240" to-port="1" />
		<edge from-layer="240" from-port="2" to-layer="242" to-port="0" />
		<edge from-layer="241" from-port="0" to-layer="242" to-port="1" />
		<edge from-layer="242" from-port="2" to-layer="245" to-port="0" />
		<edge from-layer="242" from-port="2" to-layer="248" to-port="1" />
		<edge from-layer="243" from-port="0" to-layer="248" to-port="2" />
		<edge from-layer="244" from-port="0" to-layer="246" to-port="0" />
		<edge from-layer="245" from-port="1" to-layer="246" to-port="1" />
		<edge from-layer="246" from-port="2" to-layer="248" to-port="3" />
		<edge from-layer="247" from-port="0" to-layer="248" to-port="4" />
		<edge from-layer="248" from-port="5" to-layer="249" to-port="2" />
		<edge from-layer="249" from-port="3" to-layer="250" to-port="1" />
		<edge from-layer="250" from-port="2" to-layer="252" to-port="0" />
		<edge from-layer="251" from-port="0" to-layer="252" to-port="1" />
		<edge from-layer="252" from-port="2" to-layer="254" to-port="0" />
		<edge from-layer="253" from-port="0" to-layer="254" to-port="1" />
		<edge from-layer="254" from-port="2" to-layer="256" to-port="0" />
		<edge from-layer="255" from-port="0" to-layer="256" to-port="1" />
		<edge from-layer="256" from-port="2" to-layer="359" to-port="0" />
		<edge from-layer="256" from-port="2" to-layer="258" to-port="0" />
		<edge from-layer="256" from-port="2" to-layer="318" to-port="0" />
		<edge from-layer="257" from-port="0" to-layer="258" to-port="2" />
		<edge from-layer="258" from-port="3" to-layer="284" to-port="0" />
		<edge from-layer="259" from-port="1" to-layer="262" to-port="0" />
		<edge from-layer="260" from-port="0" to-layer="262" to-port="1" />
		<edge from-layer="261" from-port="0" to-layer="262" to-port="2" />
		<edge from-layer="262" from-port="3" to-layer="264" to-port="0" />
		<edge from-layer="262" from-port="3" to-layer="410" to-port="0" />
		<edge from-layer="262" from-port="3" to-layer="291" to-port="0" />
		<edge from-layer="262" from-port="3" to-layer="386" to-port="1" />
		<edge from-layer="263" from-port="0" to-layer="264" to-port="1" />
		<edge from-layer="264" from-port="2" to-layer="283" to-port="0" />
		<edge from-layer="265" from-port="1" to-layer="268" to-port="0" />
		<edge from-layer="266" from-port="0" to-layer="268" to-port="1" />
		<edge from-layer="267" from-port="0" to-layer="268" to-port="2" />
		<edge from-layer="268" from-port="3" to-layer="412" to-port="0" />
		<edge from-layer="268" from-port="3" to-layer="370" to-port="0" />
		<edge from-layer="268" from-port="3" to-layer="386" to-port="0" />
		<edge from-layer="268" from-port="3" to-layer="329" to-port="0" />
		<edge from-layer="268" from-port="3" to-layer="270" to-port="0" />
		<edge from-layer="268" from-port="3" to-layer="288" to-port="0" />
		<edge from-layer="269" from-port="0" to-layer="270" to-port="1" />
		<edge from-layer="270" from-port="2" to-layer="362" to-port="0" />
		<edge from-layer="270" from-port="2" to-layer="321" to-port="0" />
		<edge from-layer="270" from-port="2" to-layer="272" to-port="0" />
		<edge from-layer="271" from-port="0" to-layer="272" to-port="1" />
		<edge from-layer="272" from-port="2" to-layer="283" to-port="1" />
		<edge from-layer="273" from-port="1" to-layer="276" to-port="0" />
		<edge from-layer="274" from-port="0" to-layer="276" to-port="1" />
		<edge from-layer="275" from-port="0" to-layer="276" to-port="2" />
		<edge from-layer="276" from-port="3" to-layer="390" to-port="0" />
		<edge from-layer="276" from-port="3" to-layer="278" to-port="0" />
		<edge from-layer="277" from-port="0" to-layer="278" to-port="1" />
		<edge from-layer="278" from-port="2" to-layer="279" to-port="0" />
		<edge from-layer="279" from-port="1" to-layer="280" to-port="0" />
		<edge from-layer="280" from-port="1" to-layer="364" to-port="0" />
		<edge from-layer="280" from-port="1" to-layer="293" to-port="0" />
		<edge from-layer="280" from-port="1" to-layer="338" to-port="0" />
		<edge from-layer="280" from-port="1" to-layer="282" to-port="0" />
		<edge from-layer="280" from-port="1" to-layer="323" to-port="0" />
		<edge from-layer="280" from-port="1" to-layer="375" to-port="0" />
		<edge from-layer="281" from-port="0" to-layer="282" to-port="1" />
		<edge from-layer="282" from-port="2" to-layer="283" to-port="2" />
		<edge from-layer="283" from-port="3" to-layer="284" to-port="1" />
		<edge from-layer="284" from-port="2" to-layer="286" to-port="0" />
		<edge from-layer="285" from-port="0" to-layer="286" to-port="1" />
		<edge from-layer="286" from-port="2" to-layer="295" to-port="0" />
		<edge from-layer="287" from-port="0" to-layer="288" to-port="1" />
		<edge from-layer="288" from-port="2" to-layer="294" to-port="0" />
		<edge from-layer="289" from-port="0" to-layer="294" to-port="1" />
		<edge from-layer="290" from-port="0" to-layer="291" to-port="1" />
		<edge from-layer="291" from-port="2" to-layer="294" to-port="2" />
		<edge from-layer="292" from-port="0" to-layer="293" to-port="1" />
		<edge from-layer="293" from-port="2" to-layer="294" to-port="3" />
		<edge from-layer="294" from-port="4" to-layer="295" to-port="1" />
		<edge from-layer="295" from-port="2" to-layer="310" to-port="0" />
		<edge from-layer="295" from-port="2" to-layer="297" to-port="0" />
		<edge from-layer="296" from-port="0" to-layer="307" to-port="0" />
		<edge from-layer="297" from-port="1" to-layer="304" to-port="0" />
		<edge from-layer="298" from-port="0" to-layer="304" to-port="1" />
		<edge from-layer="298" from-port="0" to-layer="301" to-port="0" />
		<edge from-layer="299" from-port="0" to-layer="304" to-port="2" />
		<edge from-layer="300" from-port="0" to-layer="302" to-port="0" />
		<edge from-layer="301" from-port="1" to-layer="302" to-port="1" />
		<edge from-layer="302" from-port="2" to-layer="304" to-port="3" />
		<edge from-layer="303" from-port="0" to-layer="304" to-port="4" />
		<edge from-layer="304" from-port="5" to-layer="305" to-port="0" />
		<edge from-layer="305" from-port="1" to-layer="306" to-port="0" />
		<edge from-layer="306" from-port="1" to-layer="307" to-port="1" />
		<edge from-layer="307" from-port="2" to-layer="308" to-port="0" />
		<edge from-layer="308" from-port="1" to-layer="343" to-port="0" />
		<edge from-layer="308" from-port="1" to-layer="309" to-port="0" />
		<edge from-layer="309" from-port="1" to-layer="310" to-port="1" />
		<edge from-layer="310" from-port="2" to-layer="315" to-port="0" />
		<edge from-layer="311" from-port="0" to-layer="315" to-port="1" />
		<edge from-layer="312" from-port="0" to-layer="315" to-port="2" />
		<edge from-layer="313" from-port="0" to-layer="315" to-port="3" />
		<edge from-layer="314" from-port="0" to-layer="315" to-port="4" />
		<edge from-layer="315" from-port="5" to-layer="350" to-port="0" />
		<edge from-layer="316" from-port="0" to-layer="597" to-port="1" />
		<edge from-layer="316" from-port="0" to-layer="875" to-port="1" />
		<edge from-layer="316" from-port="0" to-layer="318" to-port="1" />
		<edge from-layer="317" from-port="0" to-layer="318" to-port="2" />
		<edge from-layer="318" from-port="3" to-layer="325" to-port="0" />
		<edge from-layer="319" from-port="0" to-layer="324" to-port="0" />
		<edge from-layer="320" from-port="0" to-layer="321" to-port="1" />
		<edge from-layer="321" from-port="2" to-layer="324" to-port="1" />
		<edge from-layer="322" from-port="0" to-layer="323" to-port="1" />
		<edge from-layer="323" from-port="2" to-layer="324" to-port="2" />
		<edge from-layer="324" from-port="3" to-layer="325" to-port="1" />
		<edge from-layer="325" from-port="2" to-layer="327" to-port="0" />
		<edge from-layer="326" from-port="0" to-layer="327" to-port="1" />
		<edge from-layer="327" from-port="2" to-layer="340" to-port="0" />
		<edge from-layer="327" from-port="2" to-layer="331" to-port="0" />
		<edge from-layer="328" from-port="0" to-layer="329" to-port="1" />
		<edge from-layer="329" from-port="2" to-layer="339" to-port="0" />
		<edge from-layer="330" from-port="0" to-layer="339" to-port="1" />
		<edge from-layer="331" from-port="1" to-layer="334" to-port="0" />
		<edge from-layer="332" from-port="0" to-layer="334" to-port="1" />
		<edge from-layer="333" from-port="0" to-layer="334" to-port="2" />
		<edge from-layer="334" from-port="3" to-layer="373" to-port="0" />
		<edge from-layer="334" from-port="3" to-layer="336" to-port="0" />
		<edge from-layer="335" from-port="0" to-layer="336" to-port="1" />
		<edge from-layer="336" from-port="2" to-layer="339" to-port="2" />
		<edge from-layer="337" from-port="0" to-layer="338" to-port="1" />
		<edge from-layer="338" from-port="2" to-layer="339" to-port="3" />
		<edge from-layer="339" from-port="4" to-layer="340" to-port="1" />
		<edge from-layer="340" from-port="2" to-layer="342" to-port="0" />
		<edge from-layer="341" from-port="0" to-layer="342" to-port="1" />
		<edge from-layer="342" from-port="2" to-layer="344" to-port="0" />
		<edge from-layer="343" from-port="1" to-layer="344" to-port="1" />
		<edge from-layer="344" from-port="2" to-layer="349" to-port="0" />
		<edge from-layer="345" from-port="0" to-layer="349" to-port="1" />
		<edge from-layer="346" from-port="0" to-layer="349" to-port="2" />
		<edge from-layer="347" from-port="0" to-layer="349" to-port="3" />
		<edge from-layer="348" from-port="0" to-layer="349" to-port="4" />
		<edge from-layer="349" from-port="5" to-layer="350" to-port="1" />
		<edge from-layer="350" from-port="2" to-layer="351" to-port="0" />
		<edge from-layer="351" from-port="1" to-layer="356" to-port="0" />
		<edge from-layer="352" from-port="0" to-layer="356" to-port="1" />
		<edge from-layer="353" from-port="0" to-layer="356" to-port="2" />
		<edge from-layer="354" from-port="0" to-layer="356" to-port="3" />
		<edge from-layer="355" from-port="0" to-layer="356" to-port="4" />
		<edge from-layer="356" from-port="5" to-layer="383" to-port="0" />
		<edge from-layer="357" from-port="0" to-layer="359" to-port="1" />
		<edge from-layer="357" from-port="0" to-layer="637" to-port="1" />
		<edge from-layer="357" from-port="0" to-layer="915" to-port="1" />
		<edge from-layer="358" from-port="0" to-layer="359" to-port="2" />
		<edge from-layer="359" from-port="3" to-layer="366" to-port="0" />
		<edge from-layer="360" from-port="0" to-layer="365" to-port="0" />
		<edge from-layer="361" from-port="0" to-layer="362" to-port="1" />
		<edge from-layer="362" from-port="2" to-layer="365" to-port="1" />
		<edge from-layer="363" from-port="0" to-layer="364" to-port="1" />
		<edge from-layer="364" from-port="2" to-layer="365" to-port="2" />
		<edge from-layer="365" from-port="3" to-layer="366" to-port="1" />
		<edge from-layer="366" from-port="2" to-layer="368" to-port="0" />
		<edge from-layer="367" from-port="0" to-layer="368" to-port="1" />
		<edge from-layer="368" from-port="2" to-layer="377" to-port="0" />
		<edge from-layer="369" from-port="0" to-layer="370" to-port="1" />
		<edge from-layer="370" from-port="2" to-layer="376" to-port="0" />
		<edge from-layer="371" from-port="0" to-layer="376" to-port="1" />
		<edge from-layer="372" from-port="0" to-layer="373" to-port="1" />
		<edge from-layer="373" from-port="2" to-layer="376" to-port="2" />
		<edge from-layer="374" from-port="0" to-layer="375" to-port="1" />
		<edge from-layer="375" from-port="2" to-layer="376" to-port="3" />
		<edge from-layer="376" from-port="4" to-layer="377" to-port="1" />
		<edge from-layer="377" from-port="2" to-layer="382" to-port="0" />
		<edge from-layer="378" from-port="0" to-layer="382" to-port="1" />
		<edge from-layer="379" from-port="0" to-layer="382" to-port="2" />
		<edge from-layer="380" from-port="0" to-layer="382" to-port="3" />
		<edge from-layer="381" from-port="0" to-layer="382" to-port="4" />
		<edge from-layer="382" from-port="5" to-layer="383" to-port="1" />
		<edge from-layer="383" from-port="2" to-layer="385" to-port="0" />
		<edge from-layer="384" from-port="0" to-layer="385" to-port="1" />
		<edge from-layer="385" from-port="2" to-layer="392" to-port="0" />
		<edge from-layer="386" from-port="2" to-layer="388" to-port="0" />
		<edge from-layer="387" from-port="0" to-layer="388" to-port="1" />
		<edge from-layer="388" from-port="2" to-layer="391" to-port="0" />
		<edge from-layer="389" from-port="0" to-layer="390" to-port="1" />
		<edge from-layer="390" from-port="2" to-layer="391" to-port="1" />
		<edge from-layer="391" from-port="2" to-layer="392" to-port="1" />
		<edge from-layer="392" from-port="2" to-layer="397" to-port="0" />
		<edge from-layer="393" from-port="0" to-layer="397" to-port="1" />
		<edge from-layer="394" from-port="0" to-layer="397" to-port="2" />
		<edge from-layer="395" from-port="0" to-layer="397" to-port="3" />
		<edge from-layer="396" from-port="0" to-layer="397" to-port="4" />
		<edge from-layer="397" from-port="5" to-layer="402" to-port="0" />
		<edge from-layer="398" from-port="0" to-layer="399" to-port="0" />
		<edge from-layer="399" from-port="1" to-layer="401" to-port="0" />
		<edge from-layer="400" from-port="0" to-layer="401" to-port="1" />
		<edge from-layer="401" from-port="2" to-layer="402" to-port="1" />
		<edge from-layer="402" from-port="2" to-layer="404" to-port="0" />
		<edge from-layer="403" from-port="0" to-layer="404" to-port="1" />
		<edge from-layer="404" from-port="2" to-layer="408" to-port="0" />
		<edge from-layer="405" from-port="0" to-layer="407" to-port="0" />
		<edge from-layer="406" from-port="0" to-layer="407" to-port="1" />
		<edge from-layer="407" from-port="2" to-layer="408" to-port="1" />
		<edge from-layer="408" from-port="2" to-layer="413" to-port="0" />
		<edge from-layer="408" from-port="2" to-layer="420" to-port="0" />
		<edge from-layer="409" from-port="0" to-layer="410" to-port="1" />
		<edge from-layer="410" from-port="2" to-layer="419" to-port="0" />
		<edge from-layer="411" from-port="0" to-layer="412" to-port="1" />
		<edge from-layer="412" from-port="2" to-layer="419" to-port="1" />
		<edge from-layer="413" from-port="1" to-layer="416" to-port="0" />
		<edge from-layer="414" from-port="0" to-layer="416" to-port="1" />
		<edge from-layer="415" from-port="0" to-layer="416" to-port="2" />
		<edge from-layer="416" from-port="3" to-layer="418" to-port="0" />
		<edge from-layer="417" from-port="0" to-layer="418" to-port="1" />
		<edge from-layer="418" from-port="2" to-layer="419" to-port="2" />
		<edge from-layer="419" from-port="3" to-layer="420" to-port="1" />
		<edge from-layer="420" from-port="2" to-layer="422" to-port="0" />
		<edge from-layer="421" from-port="0" to-layer="422" to-port="1" />
		<edge from-layer="422" from-port="2" to-layer="423" to-port="1" />
		<edge from-layer="423" from-port="2" to-layer="424" to-port="1" />
		<edge from-layer="424" from-port="2" to-layer="468" to-port="0" />
		<edge from-layer="424" from-port="2" to-layer="432" to-port="0" />
		<edge from-layer="425" from-port="0" to-layer="467" to-port="0" />
		<edge from-layer="426" from-port="0" to-layer="466" to-port="0" />
		<edge from-layer="427" from-port="0" to-layer="447" to-port="0" />
		<edge from-layer="428" from-port="0" to-layer="431" to-port="0" />
		<edge from-layer="429" from-port="0" to-layer="431" to-port="1" />
		<edge from-layer="430" from-port="0" to-layer="431" to-port="2" />
		<edge from-layer="431" from-port="3" to-layer="432" to-port="1" />
		<edge from-layer="432" from-port="2" to-layer="434" to-port="0" />
		<edge from-layer="433" from-port="0" to-layer="434" to-port="1" />
		<edge from-layer="434" from-port="2" to-layer="436" to-port="0" />
		<edge from-layer="435" from-port="0" to-layer="436" to-port="1" />
		<edge from-layer="436" from-port="2" to-layer="441" to-port="0" />
		<edge from-layer="437" from-port="0" to-layer="441" to-port="1" />
		<edge from-layer="438" from-port="0" to-layer="441" to-port="2" />
		<edge from-layer="439" from-port="0" to-layer="441" to-port="3" />
		<edge from-layer="440" from-port="0" to-layer="441" to-port="4" />
		<edge from-layer="441" from-port="5" to-layer="446" to-port="0" />
		<edge from-layer="442" from-port="0" to-layer="443" to-port="0" />
		<edge from-layer="443" from-port="1" to-layer="445" to-port="0" />
		<edge from-layer="444" from-port="0" to-layer="445" to-port="1" />
		<edge from-layer="445" from-port="2" to-layer="446" to-port="1" />
		<edge from-layer="446" from-port="2" to-layer="447" to-port="1" />
		<edge from-layer="447" from-port="2" to-layer="453" to-port="0" />
		<edge from-layer="447" from-port="2" to-layer="449" to-port="0" />
		<edge from-layer="448" from-port="0" to-layer="449" to-port="1" />
		<edge from-layer="449" from-port="2" to-layer="450" to-port="0" />
		<edge from-layer="450" from-port="1" to-layer="452" to-port="0" />
		<edge from-layer="451" from-port="0" to-layer="452" to-port="1" />
		<edge from-layer="452" from-port="2" to-layer="453" to-port="1" />
		<edge from-layer="453" from-port="2" to-layer="455" to-port="0" />
		<edge from-layer="454" from-port="0" to-layer="455" to-port="1" />
		<edge from-layer="455" from-port="2" to-layer="460" to-port="0" />
		<edge from-layer="456" from-port="0" to-layer="460" to-port="1" />
		<edge from-layer="457" from-port="0" to-layer="460" to-port="2" />
		<edge from-layer="458" from-port="0" to-layer="460" to-port="3" />
		<edge from-layer="459" from-port="0" to-layer="460" to-port="4" />
		<edge from-layer="460" from-port="5" to-layer="465" to-port="0" />
		<edge from-layer="461" from-port="0" to-layer="462" to-port="0" />
		<edge from-layer="462" from-port="1" to-layer="464" to-port="0" />
		<edge from-layer="463" from-port="0" to-layer="464" to-port="1" />
		<edge from-layer="464" from-port="2" to-layer="465" to-port="1" />
		<edge from-layer="465" from-port="2" to-layer="466" to-port="1" />
		<edge from-layer="466" from-port="2" to-layer="467" to-port="1" />
		<edge from-layer="467" from-port="2" to-layer="468" to-port="1" />
		<edge from-layer="468" from-port="2" to-layer="475" to-port="0" />
		<edge from-layer="468" from-port="2" to-layer="702" to-port="0" />
		<edge from-layer="469" from-port="0" to-layer="701" to-port="0" />
		<edge from-layer="470" from-port="0" to-layer="492" to-port="0" />
		<edge from-layer="471" from-port="0" to-layer="474" to-port="0" />
		<edge from-layer="472" from-port="0" to-layer="474" to-port="1" />
		<edge from-layer="473" from-port="0" to-layer="474" to-port="2" />
		<edge from-layer="474" from-port="3" to-layer="475" to-port="1" />
		<edge from-layer="475" from-port="2" to-layer="477" to-port="0" />
		<edge from-layer="476" from-port="0" to-layer="477" to-port="1" />
		<edge from-layer="477" from-port="2" to-layer="479" to-port="0" />
		<edge from-layer="478" from-port="0" to-layer="479" to-port="1" />
		<edge from-layer="479" from-port="2" to-layer="481" to-port="0" />
		<edge from-layer="480" from-port="0" to-layer="481" to-port="1" />
		<edge from-layer="481" from-port="2" to-layer="486" to-port="0" />
		<edge from-layer="482" from-port="0" to-layer="486" to-port="1" />
		<edge from-layer="483" from-port="0" to-layer="486" to-port="2" />
		<edge from-layer="484" from-port="0" to-layer="486" to-port="3" />
		<edge from-layer="485" from-port="0" to-layer="486" to-port="4" />
		<edge from-layer="486" from-port="5" to-layer="553" to-port="0" />
		<edge from-layer="486" from-port="5" to-layer="545" to-port="0" />
		<edge from-layer="486" from-port="5" to-layer="539" to-port="0" />
		<edge from-layer="486" from-port="5" to-layer="506" to-port="0" />
		<edge from-layer="486" from-port="5" to-layer="491" to-port="0" />
		<edge from-layer="487" from-port="0" to-layer="488" to-port="0" />
		<edge from-layer="488" from-port="1" to-layer="490" to-port="0" />
		<edge from-layer="489" from-port="0" to-layer="490" to-port="1" />
		<edge from-layer="490" from-port="2" to-layer="491" to-port="1" />
		<edge from-layer="491" from-port="2" to-layer="492" to-port="1" />
		<edge from-layer="492" from-port="2" to-layer="530" to-port="0" />
		<edge from-layer="492" from-port="2" to-layer="493" to-port="0" />
		<edge from-layer="493" from-port="1" to-layer="504" to-port="0" />
		<edge from-layer="493" from-port="1" to-layer="528" to-port="0" />
		<edge from-layer="494" from-port="0" to-layer="501" to-port="0" />
		<edge from-layer="494" from-port="0" to-layer="504" to-port="1" />
		<edge from-layer="495" from-port="0" to-layer="497" to-port="0" />
		<edge from-layer="496" from-port="0" to-layer="497" to-port="1" />
		<edge from-layer="497" from-port="2" to-layer="499" to-port="0" />
		<edge from-layer="497" from-port="2" to-layer="520" to-port="0" />
		<edge from-layer="498" from-port="0" to-layer="499" to-port="1" />
		<edge from-layer="499" from-port="2" to-layer="504" to-port="2" />
		<edge from-layer="500" from-port="0" to-layer="502" to-port="0" />
		<edge from-layer="501" from-port="1" to-layer="502" to-port="1" />
		<edge from-layer="502" from-port="2" to-layer="504" to-port="3" />
		<edge from-layer="503" from-port="0" to-layer="504" to-port="4" />
		<edge from-layer="504" from-port="5" to-layer="529" to-port="0" />
		<edge from-layer="505" from-port="0" to-layer="518" to-port="0" />
		<edge from-layer="506" from-port="1" to-layer="513" to-port="0" />
		<edge from-layer="507" from-port="0" to-layer="510" to-port="0" />
		<edge from-layer="507" from-port="0" to-layer="513" to-port="1" />
		<edge from-layer="508" from-port="0" to-layer="513" to-port="2" />
		<edge from-layer="509" from-port="0" to-layer="511" to-port="0" />
		<edge from-layer="510" from-port="1" to-layer="511" to-port="1" />
		<edge from-layer="511" from-port="2" to-layer="513" to-port="3" />
		<edge from-layer="512" from-port="0" to-layer="513" to-port="4" />
		<edge from-layer="513" from-port="5" to-layer="515" to-port="0" />
		<edge from-layer="514" from-port="0" to-layer="515" to-port="1" />
		<edge from-layer="515" from-port="2" to-layer="517" to-port="0" />
		<edge from-layer="516" from-port="0" to-layer="517" to-port="1" />
		<edge from-layer="517" from-port="2" to-layer="518" to-port="1" />
		<edge from-layer="518" from-port="2" to-layer="529" to-port="1" />
		<edge from-layer="519" from-port="0" to-layer="520" to-port="1" />
		<edge from-layer="520" from-port="2" to-layer="522" to-port="0" />
		<edge from-layer="521" from-port="0" to-layer="522" to-port="1" />
		<edge from-layer="522" from-port="2" to-layer="528" to-port="1" />
		<edge from-layer="522" from-port="2" to-layer="525" to-port="0" />
		<edge from-layer="523" from-port="0" to-layer="528" to-port="2" />
		<edge from-layer="524" from-port="0" to-layer="526" to-port="0" />
		<edge from-layer="525" from-port="1" to-layer="526" to-port="1" />
		<edge from-layer="526" from-port="2" to-layer="528" to-port="3" />
		<edge from-layer="527" from-port="0" to-layer="528" to-port="4" />
		<edge from-layer="528" from-port="5" to-layer="529" to-port="2" />
		<edge from-layer="529" from-port="3" to-layer="530" to-port="1" />
		<edge from-layer="530" from-port="2" to-layer="532" to-port="0" />
		<edge from-layer="531" from-port="0" to-layer="532" to-port="1" />
		<edge from-layer="532" from-port="2" to-layer="534" to-port="0" />
		<edge from-layer="533" from-port="0" to-layer="534" to-port="1" />
		<edge from-layer="534" from-port="2" to-layer="536" to-port="0" />
		<edge from-layer="535" from-port="0" to-layer="536" to-port="1" />
		<edge from-layer="536" from-port="2" to-layer="637" to-port="0" />
		<edge from-layer="536" from-port="2" to-layer="597" to-port="0" />
		<edge from-layer="536" from-port="2" to-layer="538" to-port="0" />
		<edge from-layer="537" from-port="0" to-layer="538" to-port="2" />
		<edge from-layer="538" from-port="3" to-layer="564" to-port="0" />
		<edge from-layer="539" from-port="1" to-layer="542" to-port="0" />
		<edge from-layer="540" from-port="0" to-layer="542" to-port="1" />
		<edge from-layer="541" from-port="0" to-layer="542" to-port="2" />
		<edge from-layer="542" from-port="3" to-layer="544" to-port="0" />
		<edge from-layer="542" from-port="3" to-layer="571" to-port="0" />
		<edge from-layer="542" from-port="3" to-layer="688" to-port="0" />
		<edge from-layer="542" from-port="3" to-layer="664" to-port="1" />
		<edge from-layer="543" from-port="0" to-layer="544" to-port="1" />
		<edge from-layer="544" from-port="2" to-layer="563" to-port="0" />
		<edge from-layer="545" from-port="1" to-layer="548" to-port="0" />
		<edge from-layer="546" from-port="0" to-layer="548" to-port="1" />
		<edge from-layer="547" from-port="0" to-layer="548" to-port="2" />
		<edge from-layer="548" from-port="3" to-layer="664" to-port="0" />
		<edge from-layer="548" from-port="3" to-layer="690" to-port="0" />
		<edge from-layer="548" from-port="3" to-layer="568" to-port="0" />
		<edge from-layer="548" from-port="3" to-layer="608" to-port="0" />
		<edge from-layer="548" from-port="3" to-layer="648" to-port="0" />
		<edge from-layer="548" from-port="3" to-layer="550" to-port="0" />
		<edge from-layer="549" from-port="0" to-layer="550" to-port="1" />
		<edge from-layer="550" from-port="2" to-layer="640" to-port="0" />
		<edge from-layer="550" from-port="2" to-layer="552" to-port="0" />
		<edge from-layer="550" from-port="2" to-layer="600" to-port="0" />
		<edge from-layer="551" from-port="0" to-layer="552" to-port="1" />
		<edge from-layer="552" from-port="2" to-layer="563" to-port="1" />
		<edge from-layer="553" from-port="1" to-layer="556" to-port="0" />
		<edge from-layer="554" from-port="0" to-layer="556" to-port="1" />
		<edge from-layer="555" from-port="0" to-layer="556" to-port="2" />
		<edge from-layer="556" from-port="3" to-layer="668" to-port="0" />
		<edge from-layer="556" from-port="3" to-layer="558" to-port="0" />
		<edge from-layer="557" from-port="0" to-layer="558" to-port="1" />
		<edge from-layer="558" from-port="2" to-layer="559" to-port="0" />
		<edge from-layer="559" from-port="1" to-layer="560" to-port="0" />
		<edge from-layer="560" from-port="1" to-layer="573" to-port="0" />
		<edge from-layer="560" from-port="1" to-layer="642" to-port="0" />
		<edge from-layer="560" from-port="1" to-layer="653" to-port="0" />
		<edge from-layer="560" from-port="1" to-layer="617" to-port="0" />
		<edge from-layer="560" from-port="1" to-layer="602" to-port="0" />
		<edge from-layer="560" from-port="1" to-layer="562" to-port="0" />
		<edge from-layer="561" from-port="0" to-layer="562" to-port="1" />
		<edge from-layer="562" from-port="2" to-layer="563" to-port="2" />
		<edge from-layer="563" from-port="3" to-layer="564" to-port="1" />
		<edge from-layer="564" from-port="2" to-layer="566" to-port="0" />
		<edge from-layer="565" from-port="0" to-layer="566" to-port="1" />
		<edge from-layer="566" from-port="2" to-layer="575" to-port="0" />
		<edge from-layer="567" from-port="0" to-layer="568" to-port="1" />
		<edge from-layer="568" from-port="2" to-layer="574" to-port="0" />
		<edge from-layer="569" from-port="0" to-layer="574" to-port="1" />
		<edge from-layer="570" from-port="0" to-layer="571" to-port="1" />
		<edge from-layer="571" from-port="2" to-layer="574" to-port="2" />
		<edge from-layer="572" from-port="0" to-layer="573" to-port="1" />
		<edge from-layer="573" from-port="2" to-layer="574" to-port="3" />
		<edge from-layer="574" from-port="4" to-layer="575" to-port="1" />
		<edge from-layer="575" from-port="2" to-layer="577" to-port="0" />
		<edge from-layer="575" from-port="2" to-layer="590" to-port="0" />
		<edge from-layer="576" from-port="0" to-layer="587" to-port="0" />
		<edge from-layer="577" from-port="1" to-layer="584" to-port="0" />
		<edge from-layer="578" from-port="0" to-layer="584" to-port="1" />
		<edge from-layer="578" from-port="0" to-layer="581" to-port="0" />
		<edge from-layer="579" from-port="0" to-layer="584" to-port="2" />
		<edge from-layer="580" from-port="0" to-layer="582" to-port="0" />
		<edge from-layer="581" from-port="1" to-layer="582" to-port="1" />
		<edge from-layer="582" from-port="2" to-layer="584" to-port="3" />
		<edge from-layer="583" from-port="0" to-layer="584" to-port="4" />
		<edge from-layer="584" from-port="5" to-layer="585" to-port="0" />
		<edge from-layer="585" from-port="1" to-layer="586" to-port="0" />
		<edge from-layer="586" from-port="1" to-layer="587" to-port="1" />
		<edge from-layer="587" from-port="2" to-layer="588" to-port="0" />
		<edge from-layer="588" from-port="1" to-layer="589" to-port="0" />
		<edge from-layer="588" from-port="1" to-layer="622" to-port="0" />
		<edge from-layer="589" from-port="1" to-layer="590" to-port="1" />
		<edge from-layer="590" from-port="2" to-layer="595" to-port="0" />
		<edge from-layer="591" from-port="0" to-layer="595" to-port="1" />
		<edge from-layer="592" from-port="0" to-layer="595" to-port="2" />
		<edge from-layer="593" from-port="0" to-layer="595" to-port="3" />
		<edge from-layer="594" from-port="0" to-layer="595" to-port="4" />
		<edge from-layer="595" from-port="5" to-layer="629" to-port="0" />
		<edge from-layer="596" from-port="0" to-layer="597" to-port="2" />
		<edge from-layer="597" from-port="3" to-layer="604" to-port="0" />
		<edge from-layer="598" from-port="0" to-layer="603" to-port="0" />
		<edge from-layer="599" from-port="0" to-layer="600" to-port="1" />
		<edge from-layer="600" from-port="2" to-layer="603" to-port="1" />
		<edge from-layer="601" from-port="0" to-layer="602" to-port="1" />
		<edge from-layer="602" from-port="2" to-layer="603" to-port="2" />
		<edge from-layer="603" from-port="3" to-layer="604" to-port="1" />
		<edge from-layer="604" from-port="2" to-layer="606" to-port="0" />
		<edge from-layer="605" from-port="0" to-layer="606" to-port="1" />
		<edge from-layer="606" from-port="2" to-layer="619" to-port="0" />
		<edge from-layer="606" from-port="2" to-layer="610" to-port="0" />
		<edge from-layer="607" from-port="0" to-layer="608" to-port="1" />
		<edge from-layer="608" from-port="2" to-layer="618" to-port="0" />
		<edge from-layer="609" from-port="0" to-layer="618" to-port="1" />
		<edge from-layer="610" from-port="1" to-layer="613" to-port="0" />
		<edge from-layer="611" from-port="0" to-layer="613" to-port="1" />
		<edge from-layer="612" from-port="0" to-layer="613" to-port="2" />
		<edge from-layer="613" from-port="3" to-layer="615" to-port="0" />
		<edge from-layer="613" from-port="3" to-layer="651" to-port="0" />
		<edge from-layer="614" from-port="0" to-layer="615" to-port="1" />
		<edge from-layer="615" from-port="2" to-layer="618" to-port="2" />
		<edge from-layer="616" from-port="0" to-layer="617" to-port="1" />
		<edge from-layer="617" from-port="2" to-layer="618" to-port="3" />
		<edge from-layer="618" from-port="4" to-layer="619" to-port="1" />
		<edge from-layer="619" from-port="2" to-layer="621" to-port="0" />
		<edge from-layer="620" from-port="0" to-layer="621" to-port="1" />
		<edge from-layer="621" from-port="2" to-layer="623" to-port="0" />
		<edge from-layer="622" from-port="1" to-layer="623" to-port="1" />
		<edge from-layer="623" from-port="2" to-layer="628" to-port="0" />
		<edge from-layer="624" from-port="0" to-layer="628" to-port="1" />
		<edge from-layer="625" from-port="0" to-layer="628" to-port="2" />
		<edge from-layer="626" from-port="0" to-layer="628" to-port="3" />
		<edge from-layer="627" from-port="0" to-layer="628" to-port="4" />
		<edge from-layer="628" from-port="5" to-layer="629" to-port="1" />
		<edge from-layer="629" from-port="2" to-layer="630" to-port="0" />
		<edge from-layer="630" from-port="1" to-layer="635" to-port="0" />
		<edge from-layer="631" from-port="0" to-layer="635" to-port="1" />
		<edge from-layer="632" from-port="0" to-layer="635" to-port="2" />
		<edge from-layer="633" from-port="0" to-layer="635" to-port="3" />
		<edge from-layer="634" from-port="0" to-layer="635" to-port="4" />
		<edge from-layer="635" from-port="5" to-layer="661" to-port="0" />
		<edge from-layer="636" from-port="0" to-layer="637" to-port="2" />
		<edge from-layer="637" from-port="3" to-layer="644" to-port="0" />
		<edge from-layer="638" from-port="0" to-layer="643" to-port="0" />
		<edge from-layer="639" from-port="0" to-layer="640" to-port="1" />
		<edge from-layer="640" from-port="2" to-layer="643" to-port="1" />
		<edge from-layer="641" from-port="0" to-layer="642" to-port="1" />
		<edge from-layer="642" from-port="2" to-layer="643" to-port="2" />
		<edge from-layer="643" from-port="3" to-layer="644" to-port="1" />
		<edge from-layer="644" from-port="2" to-layer="646" to-port="0" />
		<edge from-layer="645" from-port="0" to-layer="646" to-port="1" />
		<edge from-layer="646" from-port="2" to-layer="655" to-port="0" />
		<edge from-layer="647" from-port="0" to-layer="648" to-port="1" />
		<edge from-layer="648" from-port="2" to-layer="654" to-port="0" />
		<edge from-layer="649" from-port="0" to-layer="654" to-port="1" />
		<edge from-layer="650" from-port="0" to-layer="651" to-port="1" />
		<edge from-layer="651" from-port="2" to-layer="654" to-port="2" />
		<edge from-layer="652" from-port="0" to-layer="653" to-port="1" />
		<edge from-layer="653" from-port="2" to-layer="654" to-port="3" />
		<edge from-layer="654" from-port="4" to-layer="655" to-port="1" />
		<edge from-layer="655" from-port="2" to-layer="660" to-port="0" />
		<edge from-layer="656" from-port="0" to-layer="660" to-port="1" />
		<edge from-layer="657" from-port="0" to-layer="660" to-port="2" />
		<edge from-layer="658" from-port="0" to-layer="660" to-port="3" />
		<edge from-layer="659" from-port="0" to-layer="660" to-port="4" />
		<edge from-layer="660" from-port="5" to-layer="661" to-port="1" />
		<edge from-layer="661" from-port="2" to-layer="663" to-port="0" />
		<edge from-layer="662" from-port="0" to-layer="663" to-port="1" />
		<edge from-layer="663" from-port="2" to-layer="670" to-port="0" />
		<edge from-layer="664" from-port="2" to-layer="666" to-port="0" />
		<edge from-layer="665" from-port="0" to-layer="666" to-port="1" />
		<edge from-layer="666" from-port="2" to-layer="669" to-port="0" />
		<edge from-layer="667" from-port="0" to-layer="668" to-port="1" />
		<edge from-layer="668" from-port="2" to-layer="669" to-port="1" />
		<edge from-layer="669" from-port="2" to-layer="670" to-port="1" />
		<edge from-layer="670" from-port="2" to-layer="675" to-port="0" />
		<edge from-layer="671" from-port="0" to-layer="675" to-port="1" />
		<edge from-layer="672" from-port="0" to-layer="675" to-port="2" />
		<edge from-layer="673" from-port="0" to-layer="675" to-port="3" />
		<edge from-layer="674" from-port="0" to-layer="675" to-port="4" />
		<edge from-layer="675" from-port="5" to-layer="680" to-port="0" />
		<edge from-layer="676" from-port="0" to-layer="677" to-port="0" />
		<edge from-layer="677" from-port="1" to-layer="679" to-port="0" />
		<edge from-layer="678" from-port="0" to-layer="679" to-port="1" />
		<edge from-layer="679" from-port="2" to-layer="680" to-port="1" />
		<edge from-layer="680" from-port="2" to-layer="682" to-port="0" />
		<edge from-layer="681" from-port="0" to-layer="682" to-port="1" />
		<edge from-layer="682" from-port="2" to-layer="686" to-port="0" />
		<edge from-layer="683" from-port="0" to-layer="685" to-port="0" />
		<edge from-layer="684" from-port="0" to-layer="685" to-port="1" />
		<edge from-layer="685" from-port="2" to-layer="686" to-port="1" />
		<edge from-layer="686" from-port="2" to-layer="691" to-port="0" />
		<edge from-layer="686" from-port="2" to-layer="698" to-port="0" />
		<edge from-layer="687" from-port="0" to-layer="688" to-port="1" />
		<edge from-layer="688" from-port="2" to-layer="697" to-port="0" />
		<edge from-layer="689" from-port="0" to-layer="690" to-port="1" />
		<edge from-layer="690" from-port="2" to-layer="697" to-port="1" />
		<edge from-layer="691" from-port="1" to-layer="694" to-port="0" />
		<edge from-layer="692" from-port="0" to-layer="694" to-port="1" />
		<edge from-layer="693" from-port="0" to-layer="694" to-port="2" />
		<edge from-layer="694" from-port="3" to-layer="696" to-port="0" />
		<edge from-layer="695" from-port="0" to-layer="696" to-port="1" />
		<edge from-layer="696" from-port="2" to-layer="697" to-port="2" />
		<edge from-layer="697" from-port="3" to-layer="698" to-port="1" />
		<edge from-layer="698" from-port="2" to-layer="700" to-port="0" />
		<edge from-layer="699" from-port="0" to-layer="700" to-port="1" />
		<edge from-layer="700" from-port="2" to-layer="701" to-port="1" />
		<edge from-layer="701" from-port="2" to-layer="702" to-port="1" />
		<edge from-layer="702" from-port="2" to-layer="746" to-port="0" />
		<edge from-layer="702" from-port="2" to-layer="710" to-port="0" />
		<edge from-layer="703" from-port="0" to-layer="745" to-port="0" />
		<edge from-layer="704" from-port="0" to-layer="744" to-port="0" />
		<edge from-layer="705" from-port="0" to-layer="725" to-port="0" />
		<edge from-layer="706" from-port="0" to-layer="709" to-port="0" />
		<edge from-layer="707" from-port="0" to-layer="709" to-port="1" />
		<edge from-layer="708" from-port="0" to-layer="709" to-port="2" />
		<edge from-layer="709" from-port="3" to-layer="710" to-port="1" />
		<edge from-layer="710" from-port="2" to-layer="712" to-port="0" />
		<edge from-layer="711" from-port="0" to-layer="712" to-port="1" />
		<edge from-layer="712" from-port="2" to-layer="714" to-port="0" />
		<edge from-layer="713" from-port="0" to-layer="714" to-port="1" />
		<edge from-layer="714" from-port="2" to-layer="719" to-port="0" />
		<edge from-layer="715" from-port="0" to-layer="719" to-port="1" />
		<edge from-layer="716" from-port="0" to-layer="719" to-port="2" />
		<edge from-layer="717" from-port="0" to-layer="719" to-port="3" />
		<edge from-layer="718" from-port="0" to-layer="719" to-port="4" />
		<edge from-layer="719" from-port="5" to-layer="724" to-port="0" />
		<edge from-layer="720" from-port="0" to-layer="721" to-port="0" />
		<edge from-layer="721" from-port="1" to-layer="723" to-port="0" />
		<edge from-layer="722" from-port="0" to-layer="723" to-port="1" />
		<edge from-layer="723" from-port="2" to-layer="724" to-port="1" />
		<edge from-layer="724" from-port="2" to-layer="725" to-port="1" />
		<edge from-layer="725" from-port="2" to-layer="727" to-port="0" />
		<edge from-layer="725" from-port="2" to-layer="731" to-port="0" />
		<edge from-layer="726" from-port="0" to-layer="727" to-port="1" />
		<edge from-layer="727" from-port="2" to-layer="728" to-port="0" />
		<edge from-layer="728" from-port="1" to-layer="730" to-port="0" />
		<edge from-layer="729" from-port="0" to-layer="730" to-port="1" />
		<edge from-layer="730" from-port="2" to-layer="731" to-port="1" />
		<edge from-layer="731" from-port="2" to-layer="733" to-port="0" />
		<edge from-layer="732" from-port="0" to-layer="733" to-port="1" />
		<edge from-layer="733" from-port="2" to-layer="738" to-port="0" />
		<edge from-layer="734" from-port="0" to-layer="738" to-port="1" />
		<edge from-layer="735" from-port="0" to-layer="738" to-port="2" />
		<edge from-layer="736" from-port="0" to-layer="738" to-port="3" />
		<edge from-layer="737" from-port="0" to-layer="738" to-port="4" />
		<edge from-layer="738" from-port="5" to-layer="743" to-port="0" />
		<edge from-layer="739" from-port="0" to-layer="740" to-port="0" />
		<edge from-layer="740" from-port="1" to-layer="742" to-port="0" />
		<edge from-layer="741" from-port="0" to-layer="742" to-port="1" />
		<edge from-layer="742" from-port="2" to-layer="743" to-port="1" />
		<edge from-layer="743" from-port="2" to-layer="744" to-port="1" />
		<edge from-layer="744" from-port="2" to-layer="745" to-port="1" />
		<edge from-layer="745" from-port="2" to-layer="746" to-port="1" />
		<edge from-layer="746" from-port="2" to-layer="753" to-port="0" />
		<edge from-layer="746" from-port="2" to-layer="980" to-port="0" />
		<edge from-layer="747" from-port="0" to-layer="979" to-port="0" />
		<edge from-layer="748" from-port="0" to-layer="770" to-port="0" />
		<edge from-layer="749" from-port="0" to-layer="752" to-port="0" />
		<edge from-layer="750" from-port="0" to-layer="752" to-port="1" />
		<edge from-layer="751" from-port="0" to-layer="752" to-port="2" />
		<edge from-layer="752" from-port="3" to-layer="753" to-port="1" />
		<edge from-layer="753" from-port="2" to-layer="755" to-port="0" />
		<edge from-layer="754" from-port="0" to-layer="755" to-port="1" />
		<edge from-layer="755" from-port="2" to-layer="757" to-port="0" />
		<edge from-layer="756" from-port="0" to-layer="757" to-port="1" />
		<edge from-layer="757" from-port="2" to-layer="759" to-port="0" />
		<edge from-layer="758" from-port="0" to-layer="759" to-port="1" />
		<edge from-layer="759" from-port="2" to-layer="764" to-port="0" />
		<edge from-layer="760" from-port="0" to-layer="764" to-port="1" />
		<edge from-layer="761" from-port="0" to-layer="764" to-port="2" />
		<edge from-layer="762" from-port="0" to-layer="764" to-port="3" />
		<edge from-layer="763" from-port="0" to-layer="764" to-port="4" />
		<edge from-layer="764" from-port="5" to-layer="784" to-port="0" />
		<edge from-layer="764" from-port="5" to-layer="817" to-port="0" />
		<edge from-layer="764" from-port="5" to-layer="769" to-port="0" />
		<edge from-layer="764" from-port="5" to-layer="823" to-port="0" />
		<edge from-layer="764" from-port="5" to-layer="831" to-port="0" />
		<edge from-layer="765" from-port="0" to-layer="766" to-port="0" />
		<edge from-layer="766" from-port="1" to-layer="768" to-port="0" />
		<edge from-layer="767" from-port="0" to-layer="768" to-port="1" />
		<edge from-layer="768" from-port="2" to-layer="769" to-port="1" />
		<edge from-layer="769" from-port="2" to-layer="770" to-port="1" />
		<edge from-layer="770" from-port="2" to-layer="771" to-port="0" />
		<edge from-layer="770" from-port="2" to-layer="808" to-port="0" />
		<edge from-layer="771" from-port="1" to-layer="806" to-port="0" />
		<edge from-layer="771" from-port="1" to-layer="782" to-port="0" />
		<edge from-layer="772" from-port="0" to-layer="779" to-port="0" />
		<edge from-layer="772" from-port="0" to-layer="782" to-port="1" />
		<edge from-layer="773" from-port="0" to-layer="775" to-port="0" />
		<edge from-layer="774" from-port="0" to-layer="775" to-port="1" />
		<edge from-layer="775" from-port="2" to-layer="798" to-port="0" />
		<edge from-layer="775" from-port="2" to-layer="777" to-port="0" />
		<edge from-layer="776" from-port="0" to-layer="777" to-port="1" />
		<edge from-layer="777" from-port="2" to-layer="782" to-port="2" />
		<edge from-layer="778" from-port="0" to-layer="780" to-port="0" />
		<edge from-layer="779" from-port="1" to-layer="780" to-port="1" />
		<edge from-layer="780" from-port="2" to-layer="782" to-port="3" />
		<edge from-layer="781" from-port="0" to-layer="782" to-port="4" />
		<edge from-layer="782" from-port="5" to-layer="807" to-port="0" />
		<edge from-layer="783" from-port="0" to-layer="796" to-port="0" />
		<edge from-layer="784" from-port="1" to-layer="791" to-port="0" />
		<edge from-layer="785" from-port="0" to-layer="788" to-port="0" />
		<edge from-layer="785" from-port="0" to-layer="791" to-port="1" />
		<edge from-layer="786" from-port="0" to-layer="791" to-port="2" />
		<edge from-layer="787" from-port="0" to-layer="789" to-port="0" />
		<edge from-layer="788" from-port="1" to-layer="789" to-port="1" />
		<edge from-layer="789" from-port="2" to-layer="791" to-port="3" />
		<edge from-layer="790" from-port="0" to-layer="791" to-port="4" />
		<edge from-layer="791" from-port="5" to-layer="793" to-port="0" />
		<edge from-layer="792" from-port="0" to-layer="793" to-port="1" />
		<edge from-layer="793" from-port="2" to-layer="795" to-port="0" />
		<edge from-layer="794" from-port="0" to-layer="795" to-port="1" />
		<edge from-layer="795" from-port="2" to-layer="796" to-port="1" />
		<edge from-layer="796" from-port="2" to-layer="807" to-port="1" />
		<edge from-layer="797" from-port="0" to-layer="798" to-port="1" />
		<edge from-layer="798" from-port="2" to-layer="800" to-port="0" />
		<edge from-layer="799" from-port="0" to-layer="800" to-port="1" />
		<edge from-layer="800" from-port="2" to-layer="806" to-port="1" />
		<edge from-layer="800" from-port="2" to-layer="803" to-port="0" />
		<edge from-layer="801" from-port="0" to-layer="806" to-port="2" />
		<edge from-layer="802" from-port="0" to-layer="804" to-port="0" />
		<edge from-layer="803" from-port="1" to-layer="804" to-port="1" />
		<edge from-layer="804" from-port="2" to-layer="806" to-port="3" />
		<edge from-layer="805" from-port="0" to-layer="806" to-port="4" />
		<edge from-layer="806" from-port="5" to-layer="807" to-port="2" />
		<edge from-layer="807" from-port="3" to-layer="808" to-port="1" />
		<edge from-layer="808" from-port="2" to-layer="810" to-port="0" />
		<edge from-layer="809" from-port="0" to-layer="810" to-port="1" />
		<edge from-layer="810" from-port="2" to-layer="812" to-port="0" />
		<edge from-layer="811" from-port="0" to-layer="812" to-port="1" />
		<edge from-layer="812" from-port="2" to-layer="814" to-port="0" />
		<edge from-layer="813" from-port="0" to-layer="814" to-port="1" />
		<edge from-layer="814" from-port="2" to-layer="875" to-port="0" />
		<edge from-layer="814" from-port="2" to-layer="816" to-port="0" />
		<edge from-layer="814" from-port="2" to-layer="915" to-port="0" />
		<edge from-layer="815" from-port="0" to-layer="816" to-port="2" />
		<edge from-layer="816" from-port="3" to-layer="842" to-port="0" />
		<edge from-layer="817" from-port="1" to-layer="820" to-port="0" />
		<edge from-layer="818" from-port="0" to-layer="820" to-port="1" />
		<edge from-layer="819" from-port="0" to-layer="820" to-port="2" />
		<edge from-layer="820" from-port="3" to-layer="966" to-port="0" />
		<edge from-layer="820" from-port="3" to-layer="942" to-port="1" />
		<edge from-layer="820" from-port="3" to-layer="849" to-port="0" />
		<edge from-layer="820" from-port="3" to-layer="822" to-port="0" />
		<edge from-layer="821" from-port="0" to-layer="822" to-port="1" />
		<edge from-layer="822" from-port="2" to-layer="841" to-port="0" />
		<edge from-layer="823" from-port="1" to-layer="826" to-port="0" />
		<edge from-layer="824" from-port="0" to-layer="826" to-port="1" />
		<edge from-layer="825" from-port="0" to-layer="826" to-port="2" />
		<edge from-layer="826" from-port="3" to-layer="968" to-port="0" />
		<edge from-layer="826" from-port="3" to-layer="926" to-port="0" />
		<edge from-layer="826" from-port="3" to-layer="886" to-port="0" />
		<edge from-layer="826" from-port="3" to-layer="828" to-port="0" />
		<edge from-layer="826" from-port="3" to-layer="942" to-port="0" />
		<edge from-layer="826" from-port="3" to-layer="846" to-port="0" />
		<edge from-layer="827" from-port="0" to-layer="828" to-port="1" />
		<edge from-layer="828" from-port="2" to-layer="830" to-port="0" />
		<edge from-layer="828" from-port="2" to-layer="878" to-port="0" />
		<edge from-layer="828" from-port="2" to-layer="918" to-port="0" />
		<edge from-layer="829" from-port="0" to-layer="830" to-port="1" />
		<edge from-layer="830" from-port="2" to-layer="841" to-port="1" />
		<edge from-layer="831" from-port="1" to-layer="834" to-port="0" />
		<edge from-layer="832" from-port="0" to-layer="834" to-port="1" />
		<edge from-layer="833" from-port="0" to-layer="834" to-port="2" />
		<edge from-layer="834" from-port="3" to-layer="946" to-port="0" />
		<edge from-layer="834" from-port="3" to-layer="836" to-port="0" />
		<edge from-layer="835" from-port="0" to-layer="836" to-port="1" />
		<edge from-layer="836" from-port="2" to-layer="837" to-port="0" />
		<edge from-layer="837" from-port="1" to-layer="838" to-port="0" />
		<edge from-layer="838" from-port="1" to-layer="880" to-port="0" />
		<edge from-layer="838" from-port="1" to-layer="920" to-port="0" />
		<edge from-layer="838" from-port="1" to-layer="931" to-port="0" />
		<edge from-layer="838" from-port="1" to-layer="840" to-port="0" />
		<edge from-layer="838" from-port="1" to-layer="851" to-port="0" />
		<edge from-layer="838" from-port="1" to-layer="895" to-port="0" />
		<edge from-layer="839" from-port="0" to-layer="840" to-port="1" />
		<edge from-layer="840" from-port="2" to-layer="841" to-port="2" />
		<edge from-layer="841" from-port="3" to-layer="842" to-port="1" />
		<edge from-layer="842" from-port="2" to-layer="844" to-port="0" />
		<edge from-layer="843" from-port="0" to-layer="844" to-port="1" />
		<edge from-layer="844" from-port="2" to-layer="853" to-port="0" />
		<edge from-layer="845" from-port="0" to-layer="846" to-port="1" />
		<edge from-layer="846" from-port="2" to-layer="852" to-port="0" />
		<edge from-layer="847" from-port="0" to-layer="852" to-port="1" />
		<edge from-layer="848" from-port="0" to-layer="849" to-port="1" />
		<edge from-layer="849" from-port="2" to-layer="852" to-port="2" />
		<edge from-layer="850" from-port="0" to-layer="851" to-port="1" />
		<edge from-layer="851" from-port="2" to-layer="852" to-port="3" />
		<edge from-layer="852" from-port="4" to-layer="853" to-port="1" />
		<edge from-layer="853" from-port="2" to-layer="855" to-port="0" />
		<edge from-layer="853" from-port="2" to-layer="868" to-port="0" />
		<edge from-layer="854" from-port="0" to-layer="865" to-port="0" />
		<edge from-layer="855" from-port="1" to-layer="862" to-port="0" />
		<edge from-layer="856" from-port="0" to-layer="862" to-port="1" />
		<edge from-layer="856" from-port="0" to-layer="859" to-port="0" />
		<edge from-layer="857" from-port="0" to-layer="862" to-port="2" />
		<edge from-layer="858" from-port="0" to-layer="860" to-port="0" />
		<edge from-layer="859" from-port="1" to-layer="860" to-port="1" />
		<edge from-layer="860" from-port="2" to-layer="862" to-port="3" />
		<edge from-layer="861" from-port="0" to-layer="862" to-port="4" />
		<edge from-layer="862" from-port="5" to-layer="863" to-port="0" />
		<edge from-layer="863" from-port="1" to-layer="864" to-port="0" />
		<edge from-layer="864" from-port="1" to-layer="865" to-port="1" />
		<edge from-layer="865" from-port="2" to-layer="866" to-port="0" />
		<edge from-layer="866" from-port="1" to-layer="900" to-port="0" />
		<edge from-layer="866" from-port="1" to-layer="867" to-port="0" />
		<edge from-layer="867" from-port="1" to-layer="868" to-port="1" />
		<edge from-layer="868" from-port="2" to-layer="873" to-port="0" />
		<edge from-layer="869" from-port="0" to-layer="873" to-port="1" />
		<edge from-layer="870" from-port="0" to-layer="873" to-port="2" />
		<edge from-layer="871" from-port="0" to-layer="873" to-port="3" />
		<edge from-layer="872" from-port="0" to-layer="873" to-port="4" />
		<edge from-layer="873" from-port="5" to-layer="907" to-port="0" />
		<edge from-layer="874" from-port="0" to-layer="875" to-port="2" />
		<edge from-layer="875" from-port="3" to-layer="882" to-port="0" />
		<edge from-layer="876" from-port="0" to-layer="881" to-port="0" />
		<edge from-layer="877" from-port="0" to-layer="878" to-port="1" />
		<edge from-layer="878" from-port="2" to-layer="881" to-port="1" />
		<edge from-layer="879" from-port="0" to-layer="880" to-port="1" />
		<edge from-layer="880" from-port="2" to-layer="881" to-port="2" />
		<edge from-layer="881" from-port="3" to-layer="882" to-port="1" />
		<edge from-layer="882" from-port="2" to-layer="884" to-port="0" />
		<edge from-layer="883" from-port="0" to-layer="884" to-port="1" />
		<edge from-layer="884" from-port="2" to-layer="888" to-port="0" />
		<edge from-layer="884" from-port="2" to-layer="897" to-port="0" />
		<edge from-layer="885" from-port="0" to-layer="886" to-port="1" />
		<edge from-layer="886" from-port="2" to-layer="896" to-port="0" />
		<edge from-layer="887" from-port="0" to-layer="896" to-port="1" />
		<edge from-layer="888" from-port="1" to-layer="891" to-port="0" />
		<edge from-layer="889" from-port="0" to-layer="891" to-port="1" />
		<edge from-layer="890" from-port="0" to-layer="891" to-port="2" />
		<edge from-layer="891" from-port="3" to-layer="893" to-port="0" />
		<edge from-layer="891" from-port="3" to-layer="929" to-port="0" />
		<edge from-layer="892" from-port="0" to-layer="893" to-port="1" />
		<edge from-layer="893" from-port="2" to-layer="896" to-port="2" />
		<edge from-layer="894" from-port="0" to-layer="895" to-port="1" />
		<edge from-layer="895" from-port="2" to-layer="896" to-port="3" />
		<edge from-layer="896" from-port="4" to-layer="897" to-port="1" />
		<edge from-layer="897" from-port="2" to-layer="899" to-port="0" />
		<edge from-layer="898" from-port="0" to-layer="899" to-port="1" />
		<edge from-layer="899" from-port="2" to-layer="901" to-port="0" />
		<edge from-layer="900" from-port="1" to-layer="901" to-port="1" />
		<edge from-layer="901" from-port="2" to-layer="906" to-port="0" />
		<edge from-layer="902" from-port="0" to-layer="906" to-port="1" />
		<edge from-layer="903" from-port="0" to-layer="906" to-port="2" />
		<edge from-layer="904" from-port="0" to-layer="906" to-port="3" />
		<edge from-layer="905" from-port="0" to-layer="906" to-port="4" />
		<edge from-layer="906" from-port="5" to-layer="907" to-port="1" />
		<edge from-layer="907" from-port="2" to-layer="908" to-port="0" />
		<edge from-layer="908" from-port="1" to-layer="913" to-port="0" />
		<edge from-layer="909" from-port="0" to-layer="913" to-port="1" />
		<edge from-layer="910" from-port="0" to-layer="913" to-port="2" />
		<edge from-layer="911" from-port="0" to-layer="913" to-port="3" />
		<edge from-layer="912" from-port="0" to-layer="913" to-port="4" />
		<edge from-layer="913" from-port="5" to-layer="939" to-port="0" />
		<edge from-layer="914" from-port="0" to-layer="915" to-port="2" />
		<edge from-layer="915" from-port="3" to-layer="922" to-port="0" />
		<edge from-layer="916" from-port="0" to-layer="921" to-port="0" />
		<edge from-layer="917" from-port="0" to-layer="918" to-port="1" />
		<edge from-layer="918" from-port="2" to-layer="921" to-port="1" />
		<edge from-layer="919" from-port="0" to-layer="920" to-port="1" />
		<edge from-layer="920" from-port="2" to-layer="921" to-port="2" />
		<edge from-layer="921" from-port="3" to-layer="922" to-port="1" />
		<edge from-layer="922" from-port="2" to-layer="924" to-port="0" />
		<edge from-layer="923" from-port="0" to-layer="924" to-port="1" />
		<edge from-layer="924" from-port="2" to-layer="933" to-port="0" />
		<edge from-layer="925" from-port="0" to-layer="926" to-port="1" />
		<edge from-layer="926" from-port="2" to-layer="932" to-port="0" />
		<edge from-layer="927" from-port="0" to-layer="932" to-port="1" />
		<edge from-layer="928" from-port="0" to-layer="929" to-port="1" />
		<edge from-layer="929" from-port="2" to-layer="932" to-port="2" />
		<edge from-layer="930" from-port="0" to-layer="931" to-port="1" />
		<edge from-layer="931" from-port="2" to-layer="932" to-port="3" />
		<edge from-layer="932" from-port="4" to-layer="933" to-port="1" />
		<edge from-layer="933" from-port="2" to-layer="938" to-port="0" />
		<edge from-layer="934" from-port="0" to-layer="938" to-port="1" />
		<edge from-layer="935" from-port="0" to-layer="938" to-port="2" />
		<edge from-layer="936" from-port="0" to-layer="938" to-port="3" />
		<edge from-layer="937" from-port="0" to-layer="938" to-port="4" />
		<edge from-layer="938" from-port="5" to-layer="939" to-port="1" />
		<edge from-layer="939" from-port="2" to-layer="941" to-port="0" />
		<edge from-layer="940" from-port="0" to-layer="941" to-port="1" />
		<edge from-layer="941" from-port="2" to-layer="948" to-port="0" />
		<edge from-layer="942" from-port="2" to-layer="944" to-port="0" />
		<edge from-layer="943" from-port="0" to-layer="944" to-port="1" />
		<edge from-layer="944" from-port="2" to-layer="947" to-port="0" />
		<edge from-layer="945" from-port="0" to-layer="946" to-port="1" />
		<edge from-layer="946" from-port="2" to-layer="947" to-port="1" />
		<edge from-layer="947" from-port="2" to-layer="948" to-port="1" />
		<edge from-layer="948" from-port="2" to-layer="953" to-port="0" />
		<edge from-layer="949" from-port="0" to-layer="953" to-port="1" />
		<edge from-layer="950" from-port="0" to-layer="953" to-port="2" />
		<edge from-layer="951" from-port="0" to-layer="953" to-port="3" />
		<edge from-layer="952" from-port="0" to-layer="953" to-port="4" />
		<edge from-layer="953" from-port="5" to-layer="958" to-port="0" />
		<edge from-layer="954" from-port="0" to-layer="955" to-port="0" />
		<edge from-layer="955" from-port="1" to-layer="957" to-port="0" />
		<edge from-layer="956" from-port="0" to-layer="957" to-port="1" />
		<edge from-layer="957" from-port="2" to-layer="958" to-port="1" />
		<edge from-layer="958" from-port="2" to-layer="960" to-port="0" />
		<edge from-layer="959" from-port="0" to-layer="960" to-port="1" />
		<edge from-layer="960" from-port="2" to-layer="964" to-port="0" />
		<edge from-layer="961" from-port="0" to-layer="963" to-port="0" />
		<edge from-layer="962" from-port="0" to-layer="963" to-port="1" />
		<edge from-layer="963" from-port="2" to-layer="964" to-port="1" />
		<edge from-layer="964" from-port="2" to-layer="969" to-port="0" />
		<edge from-layer="964" from-port="2" to-layer="976" to-port="0" />
		<edge from-layer="965" from-port="0" to-layer="966" to-port="1" />
		<edge from-layer="966" from-port="2" to-layer="975" to-port="0" />
		<edge from-layer="967" from-port="0" to-layer="968" to-port="1" />
		<edge from-layer="968" from-port="2" to-layer="975" to-port="1" />
		<edge from-layer="969" from-port="1" to-layer="972" to-port="0" />
		<edge from-layer="970" from-port="0" to-layer="972" to-port="1" />
		<edge from-layer="971" from-port="0" to-layer="972" to-port="2" />
		<edge from-layer="972" from-port="3" to-layer="974" to-port="0" />
		<edge from-layer="973" from-port="0" to-layer="974" to-port="1" />
		<edge from-layer="974" from-port="2" to-layer="975" to-port="2" />
		<edge from-layer="975" from-port="3" to-layer="976" to-port="1" />
		<edge from-layer="976" from-port="2" to-layer="978" to-port="0" />
		<edge from-layer="977" from-port="0" to-layer="978" to-port="1" />
		<edge from-layer="978" from-port="2" to-layer="979" to-port="1" />
		<edge from-layer="979" from-port="2" to-layer="980" to-port="1" />
		<edge from-layer="980" from-port="2" to-layer="988" to-port="0" />
		<edge from-layer="980" from-port="2" to-layer="1024" to-port="0" />
		<edge from-layer="981" from-port="0" to-layer="1023" to-port="0" />
		<edge from-layer="982" from-port="0" to-layer="1022" to-port="0" />
		<edge from-layer="983" from-port="0" to-layer="1003" to-port="0" />
		<edge from-layer="984" from-port="0" to-layer="987" to-port="0" />
		<edge from-layer="985" from-port="0" to-layer="987" to-port="1" />
		<edge from-layer="986" from-port="0" to-layer="987" to-port="2" />
		<edge from-layer="987" from-port="3" to-layer="988" to-port="1" />
		<edge from-layer="988" from-port="2" to-layer="990" to-port="0" />
		<edge from-layer="989" from-port="0" to-layer="990" to-port="1" />
		<edge from-layer="990" from-port="2" to-layer="992" to-port="0" />
		<edge from-layer="991" from-port="0" to-layer="992" to-port="1" />
		<edge from-layer="992" from-port="2" to-layer="997" to-port="0" />
		<edge from-layer="993" from-port="0" to-layer="997" to-port="1" />
		<edge from-layer="994" from-port="0" to-layer="997" to-port="2" />
		<edge from-layer="995" from-port="0" to-layer="997" to-port="3" />
		<edge from-layer="996" from-port="0" to-layer="997" to-port="4" />
		<edge from-layer="997" from-port="5" to-layer="1002" to-port="0" />
		<edge from-layer="998" from-port="0" to-layer="999" to-port="0" />
		<edge from-layer="999" from-port="1" to-layer="1001" to-port="0" />
		<edge from-layer="1000" from-port="0" to-layer="1001" to-port="1" />
		<edge from-layer="1001" from-port="2" to-layer="1002" to-port="1" />
		<edge from-layer="1002" from-port="2" to-layer="1003" to-port="1" />
		<edge from-layer="1003" from-port="2" to-layer="1009" to-port="0" />
		<edge from-layer="1003" from-port="2" to-layer="1005" to-port="0" />
		<edge from-layer="1004" from-port="0" to-layer="1005" to-port="1" />
		<edge from-layer="1005" from-port="2" to-layer="1006" to-port="0" />
		<edge from-layer="1006" from-port="1" to-layer="1008" to-port="0" />
		<edge from-layer="1007" from-port="0" to-layer="1008" to-port="1" />
		<edge from-layer="1008" from-port="2" to-layer="1009" to-port="1" />
		<edge from-layer="1009" from-port="2" to-layer="1011" to-port="0" />
		<edge from-layer="1010" from-port="0" to-layer="1011" to-port="1" />
		<edge from-layer="1011" from-port="2" to-layer="1016" to-port="0" />
		<edge from-layer="1012" from-port="0" to-layer="1016" to-port="1" />
		<edge from-layer="1013" from-port="0" to-layer="1016" to-port="2" />
		<edge from-layer="1014" from-port="0" to-layer="1016" to-port="3" />
		<edge from-layer="1015" from-port="0" to-layer="1016" to-port="4" />
		<edge from-layer="1016" from-port="5" to-layer="1021" to-port="0" />
		<edge from-layer="1017" from-port="0" to-layer="1018" to-port="0" />
		<edge from-layer="1018" from-port="1" to-layer="1020" to-port="0" />
		<edge from-layer="1019" from-port="0" to-layer="1020" to-port="1" />
		<edge from-layer="1020" from-port="2" to-layer="1021" to-port="1" />
		<edge from-layer="1021" from-port="2" to-layer="1022" to-port="1" />
		<edge from-layer="1022" from-port="2" to-layer="1023" to-port="1" />
		<edge from-layer="1023" from-port="2" to-layer="1024" to-port="1" />
		<edge from-layer="1024" from-port="2" to-layer="1029" to-port="0" />
		<edge from-layer="1025" from-port="0" to-layer="1028" to-port="0" />
		<edge from-layer="1026" from-port="0" to-layer="1028" to-port="1" />
		<edge from-layer="1027" from-port="0" to-layer="1028" to-port="2" />
		<edge from-layer="1028" from-port="3" to-layer="1029" to-port="1" />
		<edge from-layer="1029" from-port="2" to-layer="1031" to-port="0" />
		<edge from-layer="1030" from-port="0" to-layer="1031" to-port="1" />
		<edge from-layer="1031" from-port="2" to-layer="1033" to-port="0" />
		<edge from-layer="1032" from-port="0" to-layer="1033" to-port="1" />
		<edge from-layer="1033" from-port="2" to-layer="1038" to-port="0" />
		<edge from-layer="1034" from-port="0" to-layer="1038" to-port="1" />
		<edge from-layer="1035" from-port="0" to-layer="1038" to-port="2" />
		<edge from-layer="1036" from-port="0" to-layer="1038" to-port="3" />
		<edge from-layer="1037" from-port="0" to-layer="1038" to-port="4" />
		<edge from-layer="1038" from-port="5" to-layer="1043" to-port="0" />
		<edge from-layer="1039" from-port="0" to-layer="1040" to-port="0" />
		<edge from-layer="1040" from-port="1" to-layer="1042" to-port="0" />
		<edge from-layer="1041" from-port="0" to-layer="1042" to-port="1" />
		<edge from-layer="1042" from-port="2" to-layer="1043" to-port="1" />
		<edge from-layer="1043" from-port="2" to-layer="1044" to-port="1" />
		<edge from-layer="1044" from-port="2" to-layer="1046" to-port="0" />
		<edge from-layer="1045" from-port="0" to-layer="1046" to-port="1" />
		<edge from-layer="1046" from-port="2" to-layer="1055" to-port="0" />
		<edge from-layer="1047" from-port="0" to-layer="1048" to-port="1" />
		<edge from-layer="1048" from-port="2" to-layer="1054" to-port="0" />
		<edge from-layer="1049" from-port="0" to-layer="1054" to-port="1" />
		<edge from-layer="1050" from-port="0" to-layer="1051" to-port="1" />
		<edge from-layer="1051" from-port="2" to-layer="1054" to-port="2" />
		<edge from-layer="1052" from-port="0" to-layer="1053" to-port="1" />
		<edge from-layer="1053" from-port="2" to-layer="1054" to-port="3" />
		<edge from-layer="1054" from-port="4" to-layer="1055" to-port="1" />
		<edge from-layer="1055" from-port="2" to-layer="1180" to-port="0" />
		<edge from-layer="1055" from-port="2" to-layer="1138" to-port="0" />
		<edge from-layer="1056" from-port="0" to-layer="1059" to-port="0" />
		<edge from-layer="1057" from-port="0" to-layer="1058" to-port="1" />
		<edge from-layer="1058" from-port="2" to-layer="1059" to-port="1" />
		<edge from-layer="1059" from-port="2" to-layer="1060" to-port="1" />
		<edge from-layer="1059" from-port="2" to-layer="1080" to-port="1" />
		<edge from-layer="1060" from-port="2" to-layer="1061" to-port="0" />
		<edge from-layer="1061" from-port="2" to-layer="1068" to-port="0" />
		<edge from-layer="1061" from-port="2" to-layer="1062" to-port="0" />
		<edge from-layer="1061" from-port="2" to-layer="1077" to-port="0" />
		<edge from-layer="1062" from-port="1" to-layer="1065" to-port="0" />
		<edge from-layer="1063" from-port="0" to-layer="1065" to-port="1" />
		<edge from-layer="1064" from-port="0" to-layer="1065" to-port="2" />
		<edge from-layer="1065" from-port="3" to-layer="1067" to-port="0" />
		<edge from-layer="1066" from-port="0" to-layer="1067" to-port="1" />
		<edge from-layer="1067" from-port="2" to-layer="1076" to-port="0" />
		<edge from-layer="1068" from-port="1" to-layer="1071" to-port="0" />
		<edge from-layer="1069" from-port="0" to-layer="1071" to-port="1" />
		<edge from-layer="1070" from-port="0" to-layer="1071" to-port="2" />
		<edge from-layer="1071" from-port="3" to-layer="1073" to-port="0" />
		<edge from-layer="1072" from-port="0" to-layer="1073" to-port="1" />
		<edge from-layer="1073" from-port="2" to-layer="1076" to-port="1" />
		<edge from-layer="1074" from-port="0" to-layer="1076" to-port="2" />
		<edge from-layer="1075" from-port="0" to-layer="1076" to-port="3" />
		<edge from-layer="1076" from-port="4" to-layer="1077" to-port="1" />
		<edge from-layer="1077" from-port="2" to-layer="1134" to-port="0" />
		<edge from-layer="1078" from-port="0" to-layer="1082" to-port="0" />
		<edge from-layer="1079" from-port="0" to-layer="1081" to-port="0" />
		<edge from-layer="1080" from-port="2" to-layer="1081" to-port="1" />
		<edge from-layer="1081" from-port="2" to-layer="1082" to-port="1" />
		<edge from-layer="1082" from-port="2" to-layer="1083" to-port="1" />
		<edge from-layer="1083" from-port="2" to-layer="1085" to-port="0" />
		<edge from-layer="1084" from-port="0" to-layer="1085" to-port="1" />
		<edge from-layer="1085" from-port="2" to-layer="1087" to-port="1" />
		<edge from-layer="1086" from-port="0" to-layer="1087" to-port="2" />
		<edge from-layer="1087" from-port="3" to-layer="1094" to-port="0" />
		<edge from-layer="1088" from-port="0" to-layer="1089" to-port="1" />
		<edge from-layer="1089" from-port="2" to-layer="1093" to-port="0" />
		<edge from-layer="1090" from-port="0" to-layer="1093" to-port="1" />
		<edge from-layer="1091" from-port="0" to-layer="1093" to-port="2" />
		<edge from-layer="1092" from-port="0" to-layer="1093" to-port="3" />
		<edge from-layer="1093" from-port="4" to-layer="1094" to-port="1" />
		<edge from-layer="1094" from-port="2" to-layer="1134" to-port="1" />
		<edge from-layer="1095" from-port="0" to-layer="1096" to-port="1" />
		<edge from-layer="1096" from-port="2" to-layer="1097" to-port="1" />
		<edge from-layer="1096" from-port="2" to-layer="1117" to-port="1" />
		<edge from-layer="1097" from-port="2" to-layer="1098" to-port="0" />
		<edge from-layer="1098" from-port="2" to-layer="1099" to-port="0" />
		<edge from-layer="1098" from-port="2" to-layer="1105" to-port="0" />
		<edge from-layer="1098" from-port="2" to-layer="1114" to-port="0" />
		<edge from-layer="1099" from-port="1" to-layer="1102" to-port="0" />
		<edge from-layer="1100" from-port="0" to-layer="1102" to-port="1" />
		<edge from-layer="1101" from-port="0" to-layer="1102" to-port="2" />
		<edge from-layer="1102" from-port="3" to-layer="1104" to-port="0" />
		<edge from-layer="1103" from-port="0" to-layer="1104" to-port="1" />
		<edge from-layer="1104" from-port="2" to-layer="1113" to-port="0" />
		<edge from-layer="1105" from-port="1" to-layer="1108" to-port="0" />
		<edge from-layer="1106" from-port="0" to-layer="1108" to-port="1" />
		<edge from-layer="1107" from-port="0" to-layer="1108" to-port="2" />
		<edge from-layer="1108" from-port="3" to-layer="1110" to-port="0" />
		<edge from-layer="1109" from-port="0" to-layer="1110" to-port="1" />
		<edge from-layer="1110" from-port="2" to-layer="1113" to-port="1" />
		<edge from-layer="1111" from-port="0" to-layer="1113" to-port="2" />
		<edge from-layer="1112" from-port="0" to-layer="1113" to-port="3" />
		<edge from-layer="1113" from-port="4" to-layer="1114" to-port="1" />
		<edge from-layer="1114" from-port="2" to-layer="1133" to-port="0" />
		<edge from-layer="1115" from-port="0" to-layer="1119" to-port="0" />
		<edge from-layer="1116" from-port="0" to-layer="1118" to-port="0" />
		<edge from-layer="1117" from-port="2" to-layer="1118" to-port="1" />
		<edge from-layer="1118" from-port="2" to-layer="1119" to-port="1" />
		<edge from-layer="1119" from-port="2" to-layer="1120" to-port="1" />
		<edge from-layer="1120" from-port="2" to-layer="1122" to-port="0" />
		<edge from-layer="1121" from-port="0" to-layer="1122" to-port="1" />
		<edge from-layer="1122" from-port="2" to-layer="1124" to-port="1" />
		<edge from-layer="1123" from-port="0" to-layer="1124" to-port="2" />
		<edge from-layer="1124" from-port="3" to-layer="1131" to-port="0" />
		<edge from-layer="1125" from-port="0" to-layer="1126" to-port="1" />
		<edge from-layer="1126" from-port="2" to-layer="1130" to-port="0" />
		<edge from-layer="1127" from-port="0" to-layer="1130" to-port="1" />
		<edge from-layer="1128" from-port="0" to-layer="1130" to-port="2" />
		<edge from-layer="1129" from-port="0" to-layer="1130" to-port="3" />
		<edge from-layer="1130" from-port="4" to-layer="1131" to-port="1" />
		<edge from-layer="1131" from-port="2" to-layer="1133" to-port="1" />
		<edge from-layer="1132" from-port="0" to-layer="1133" to-port="2" />
		<edge from-layer="1133" from-port="3" to-layer="1134" to-port="2" />
		<edge from-layer="1134" from-port="3" to-layer="1136" to-port="0" />
		<edge from-layer="1135" from-port="0" to-layer="1136" to-port="1" />
		<edge from-layer="1136" from-port="2" to-layer="1137" to-port="0" />
		<edge from-layer="1137" from-port="1" to-layer="1138" to-port="1" />
		<edge from-layer="1138" from-port="2" to-layer="1140" to-port="0" />
		<edge from-layer="1138" from-port="2" to-layer="1162" to-port="0" />
		<edge from-layer="1138" from-port="2" to-layer="1156" to-port="0" />
		<edge from-layer="1138" from-port="2" to-layer="1150" to-port="0" />
		<edge from-layer="1139" from-port="0" to-layer="1140" to-port="1" />
		<edge from-layer="1140" from-port="2" to-layer="1141" to-port="0" />
		<edge from-layer="1141" from-port="1" to-layer="1146" to-port="0" />
		<edge from-layer="1142" from-port="0" to-layer="1146" to-port="1" />
		<edge from-layer="1143" from-port="0" to-layer="1146" to-port="2" />
		<edge from-layer="1144" from-port="0" to-layer="1146" to-port="3" />
		<edge from-layer="1145" from-port="0" to-layer="1146" to-port="4" />
		<edge from-layer="1146" from-port="5" to-layer="1147" to-port="1" />
		<edge from-layer="1147" from-port="2" to-layer="1169" to-port="0" />
		<edge from-layer="1148" from-port="0" to-layer="1168" to-port="0" />
		<edge from-layer="1149" from-port="0" to-layer="1168" to-port="1" />
		<edge from-layer="1150" from-port="1" to-layer="1153" to-port="0" />
		<edge from-layer="1151" from-port="0" to-layer="1153" to-port="1" />
		<edge from-layer="1152" from-port="0" to-layer="1153" to-port="2" />
		<edge from-layer="1153" from-port="3" to-layer="1155" to-port="0" />
		<edge from-layer="1154" from-port="0" to-layer="1155" to-port="1" />
		<edge from-layer="1155" from-port="2" to-layer="1168" to-port="2" />
		<edge from-layer="1156" from-port="1" to-layer="1159" to-port="0" />
		<edge from-layer="1157" from-port="0" to-layer="1159" to-port="1" />
		<edge from-layer="1158" from-port="0" to-layer="1159" to-port="2" />
		<edge from-layer="1159" from-port="3" to-layer="1161" to-port="0" />
		<edge from-layer="1160" from-port="0" to-layer="1161" to-port="1" />
		<edge from-layer="1161" from-port="2" to-layer="1168" to-port="3" />
		<edge from-layer="1162" from-port="1" to-layer="1165" to-port="0" />
		<edge from-layer="1163" from-port="0" to-layer="1165" to-port="1" />
		<edge from-layer="1164" from-port="0" to-layer="1165" to-port="2" />
		<edge from-layer="1165" from-port="3" to-layer="1167" to-port="0" />
		<edge from-layer="1166" from-port="0" to-layer="1167" to-port="1" />
		<edge from-layer="1167" from-port="2" to-layer="1168" to-port="4" />
		<edge from-layer="1168" from-port="5" to-layer="1169" to-port="1" />
		<edge from-layer="1169" from-port="2" to-layer="1170" to-port="1" />
		<edge from-layer="1170" from-port="3" to-layer="1347" to-port="0" />
		<edge from-layer="1171" from-port="0" to-layer="1175" to-port="1" />
		<edge from-layer="1172" from-port="0" to-layer="1175" to-port="2" />
		<edge from-layer="1173" from-port="0" to-layer="1175" to-port="3" />
		<edge from-layer="1174" from-port="0" to-layer="1175" to-port="4" />
		<edge from-layer="1175" from-port="5" to-layer="1322" to-port="0" />
		<edge from-layer="1176" from-port="0" to-layer="1180" to-port="1" />
		<edge from-layer="1177" from-port="0" to-layer="1180" to-port="2" />
		<edge from-layer="1178" from-port="0" to-layer="1180" to-port="3" />
		<edge from-layer="1179" from-port="0" to-layer="1180" to-port="4" />
		<edge from-layer="1180" from-port="5" to-layer="1185" to-port="0" />
		<edge from-layer="1181" from-port="0" to-layer="1182" to-port="0" />
		<edge from-layer="1182" from-port="1" to-layer="1184" to-port="0" />
		<edge from-layer="1183" from-port="0" to-layer="1184" to-port="1" />
		<edge from-layer="1184" from-port="2" to-layer="1185" to-port="1" />
		<edge from-layer="1185" from-port="2" to-layer="1189" to-port="0" />
		<edge from-layer="1186" from-port="0" to-layer="1188" to-port="0" />
		<edge from-layer="1187" from-port="0" to-layer="1188" to-port="1" />
		<edge from-layer="1188" from-port="2" to-layer="1189" to-port="1" />
		<edge from-layer="1189" from-port="2" to-layer="1191" to-port="0" />
		<edge from-layer="1189" from-port="2" to-layer="1195" to-port="0" />
		<edge from-layer="1190" from-port="0" to-layer="1191" to-port="1" />
		<edge from-layer="1191" from-port="2" to-layer="1192" to-port="0" />
		<edge from-layer="1192" from-port="1" to-layer="1194" to-port="0" />
		<edge from-layer="1193" from-port="0" to-layer="1194" to-port="1" />
		<edge from-layer="1194" from-port="2" to-layer="1195" to-port="1" />
		<edge from-layer="1195" from-port="2" to-layer="1197" to-port="0" />
		<edge from-layer="1196" from-port="0" to-layer="1197" to-port="1" />
		<edge from-layer="1197" from-port="2" to-layer="1202" to-port="0" />
		<edge from-layer="1198" from-port="0" to-layer="1202" to-port="1" />
		<edge from-layer="1199" from-port="0" to-layer="1202" to-port="2" />
		<edge from-layer="1200" from-port="0" to-layer="1202" to-port="3" />
		<edge from-layer="1201" from-port="0" to-layer="1202" to-port="4" />
		<edge from-layer="1202" from-port="5" to-layer="1207" to-port="0" />
		<edge from-layer="1203" from-port="0" to-layer="1204" to-port="0" />
		<edge from-layer="1204" from-port="1" to-layer="1206" to-port="0" />
		<edge from-layer="1205" from-port="0" to-layer="1206" to-port="1" />
		<edge from-layer="1206" from-port="2" to-layer="1207" to-port="1" />
		<edge from-layer="1207" from-port="2" to-layer="1218" to-port="0" />
		<edge from-layer="1207" from-port="2" to-layer="1211" to-port="0" />
		<edge from-layer="1208" from-port="0" to-layer="1217" to-port="0" />
		<edge from-layer="1208" from-port="0" to-layer="1210" to-port="0" />
		<edge from-layer="1209" from-port="0" to-layer="1215" to-port="0" />
		<edge from-layer="1209" from-port="0" to-layer="1216" to-port="0" />
		<edge from-layer="1210" from-port="1" to-layer="1216" to-port="1" />
		<edge from-layer="1211" from-port="1" to-layer="1212" to-port="0" />
		<edge from-layer="1212" from-port="1" to-layer="1214" to-port="0" />
		<edge from-layer="1213" from-port="0" to-layer="1214" to-port="1" />
		<edge from-layer="1214" from-port="2" to-layer="1215" to-port="1" />
		<edge from-layer="1215" from-port="2" to-layer="1216" to-port="2" />
		<edge from-layer="1216" from-port="3" to-layer="1217" to-port="1" />
		<edge from-layer="1217" from-port="2" to-layer="1218" to-port="1" />
		<edge from-layer="1218" from-port="2" to-layer="1313" to-port="0" />
		<edge from-layer="1219" from-port="0" to-layer="1269" to-port="0" />
		<edge from-layer="1219" from-port="0" to-layer="1224" to-port="0" />
		<edge from-layer="1219" from-port="0" to-layer="1252" to-port="0" />
		<edge from-layer="1220" from-port="0" to-layer="1223" to-port="0" />
		<edge from-layer="1221" from-port="0" to-layer="1222" to-port="1" />
		<edge from-layer="1222" from-port="2" to-layer="1223" to-port="1" />
		<edge from-layer="1223" from-port="2" to-layer="1224" to-port="1" />
		<edge from-layer="1223" from-port="2" to-layer="1252" to-port="1" />
		<edge from-layer="1224" from-port="2" to-layer="1225" to-port="0" />
		<edge from-layer="1225" from-port="2" to-layer="1241" to-port="0" />
		<edge from-layer="1225" from-port="2" to-layer="1232" to-port="0" />
		<edge from-layer="1225" from-port="2" to-layer="1226" to-port="0" />
		<edge from-layer="1226" from-port="1" to-layer="1229" to-port="0" />
		<edge from-layer="1227" from-port="0" to-layer="1229" to-port="1" />
		<edge from-layer="1228" from-port="0" to-layer="1229" to-port="2" />
		<edge from-layer="1229" from-port="3" to-layer="1231" to-port="0" />
		<edge from-layer="1230" from-port="0" to-layer="1231" to-port="1" />
		<edge from-layer="1231" from-port="2" to-layer="1240" to-port="0" />
		<edge from-layer="1232" from-port="1" to-layer="1235" to-port="0" />
		<edge from-layer="1233" from-port="0" to-layer="1235" to-port="1" />
		<edge from-layer="1234" from-port="0" to-layer="1235" to-port="2" />
		<edge from-layer="1235" from-port="3" to-layer="1237" to-port="0" />
		<edge from-layer="1236" from-port="0" to-layer="1237" to-port="1" />
		<edge from-layer="1237" from-port="2" to-layer="1240" to-port="1" />
		<edge from-layer="1238" from-port="0" to-layer="1240" to-port="2" />
		<edge from-layer="1239" from-port="0" to-layer="1240" to-port="3" />
		<edge from-layer="1240" from-port="4" to-layer="1241" to-port="1" />
		<edge from-layer="1241" from-port="2" to-layer="1309" to-port="0" />
		<edge from-layer="1242" from-port="0" to-layer="1243" to-port="2" />
		<edge from-layer="1243" from-port="3" to-layer="1245" to-port="0" />
		<edge from-layer="1244" from-port="0" to-layer="1245" to-port="1" />
		<edge from-layer="1245" from-port="2" to-layer="1247" to-port="0" />
		<edge from-layer="1246" from-port="0" to-layer="1247" to-port="1" />
		<edge from-layer="1247" from-port="2" to-layer="1259" to-port="0" />
		<edge from-layer="1247" from-port="2" to-layer="1299" to-port="0" />
		<edge from-layer="1248" from-port="0" to-layer="1249" to-port="1" />
		<edge from-layer="1249" from-port="2" to-layer="1255" to-port="0" />
		<edge from-layer="1250" from-port="0" to-layer="1254" to-port="0" />
		<edge from-layer="1251" from-port="0" to-layer="1253" to-port="0" />
		<edge from-layer="1252" from-port="2" to-layer="1253" to-port="1" />
		<edge from-layer="1253" from-port="2" to-layer="1254" to-port="1" />
		<edge from-layer="1254" from-port="2" to-layer="1255" to-port="1" />
		<edge from-layer="1255" from-port="2" to-layer="1257" to-port="0" />
		<edge from-layer="1256" from-port="0" to-layer="1257" to-port="1" />
		<edge from-layer="1257" from-port="2" to-layer="1259" to-port="1" />
		<edge from-layer="1258" from-port="0" to-layer="1259" to-port="2" />
		<edge from-layer="1259" from-port="3" to-layer="1266" to-port="0" />
		<edge from-layer="1260" from-port="0" to-layer="1261" to-port="1" />
		<edge from-layer="1261" from-port="2" to-layer="1265" to-port="0" />
		<edge from-layer="1262" from-port="0" to-layer="1265" to-port="1" />
		<edge from-layer="1263" from-port="0" to-layer="1265" to-port="2" />
		<edge from-layer="1264" from-port="0" to-layer="1265" to-port="3" />
		<edge from-layer="1265" from-port="4" to-layer="1266" to-port="1" />
		<edge from-layer="1266" from-port="2" to-layer="1309" to-port="1" />
		<edge from-layer="1267" from-port="0" to-layer="1268" to-port="1" />
		<edge from-layer="1268" from-port="2" to-layer="1269" to-port="1" />
		<edge from-layer="1268" from-port="2" to-layer="1292" to-port="1" />
		<edge from-layer="1269" from-port="2" to-layer="1270" to-port="0" />
		<edge from-layer="1270" from-port="2" to-layer="1277" to-port="0" />
		<edge from-layer="1270" from-port="2" to-layer="1271" to-port="0" />
		<edge from-layer="1270" from-port="2" to-layer="1286" to-port="0" />
		<edge from-layer="1271" from-port="1" to-layer="1274" to-port="0" />
		<edge from-layer="1272" from-port="0" to-layer="1274" to-port="1" />
		<edge from-layer="1273" from-port="0" to-layer="1274" to-port="2" />
		<edge from-layer="1274" from-port="3" to-layer="1276" to-port="0" />
		<edge from-layer="1275" from-port="0" to-layer="1276" to-port="1" />
		<edge from-layer="1276" from-port="2" to-layer="1285" to-port="0" />
		<edge from-layer="1277" from-port="1" to-layer="1280" to-port="0" />
		<edge from-layer="1278" from-port="0" to-layer="1280" to-port="1" />
		<edge from-layer="1279" from-port="0" to-layer="1280" to-port="2" />
		<edge from-layer="1280" from-port="3" to-layer="1282" to-port="0" />
		<edge from-layer="1281" from-port="0" to-layer="1282" to-port="1" />
		<edge from-layer="1282" from-port="2" to-layer="1285" to-port="1" />
		<edge from-layer="1283" from-port="0" to-layer="1285" to-port="2" />
		<edge from-layer="1284" from-port="0" to-layer="1285" to-port="3" />
		<edge from-layer="1285" from-port="4" to-layer="1286" to-port="1" />
		<edge from-layer="1286" from-port="2" to-layer="1308" to-port="0" />
		<edge from-layer="1287" from-port="0" to-layer="1288" to-port="1" />
		<edge from-layer="1288" from-port="2" to-layer="1295" to-port="0" />
		<edge from-layer="1289" from-port="0" to-layer="1294" to-port="0" />
		<edge from-layer="1290" from-port="0" to-layer="1293" to-port="0" />
		<edge from-layer="1291" from-port="0" to-layer="1292" to-port="0" />
		<edge from-layer="1292" from-port="2" to-layer="1293" to-port="1" />
		<edge from-layer="1293" from-port="2" to-layer="1294" to-port="1" />
		<edge from-layer="1294" from-port="2" to-layer="1295" to-port="1" />
		<edge from-layer="1295" from-port="2" to-layer="1297" to-port="0" />
		<edge from-layer="1296" from-port="0" to-layer="1297" to-port="1" />
		<edge from-layer="1297" from-port="2" to-layer="1299" to-port="1" />
		<edge from-layer="1298" from-port="0" to-layer="1299" to-port="2" />
		<edge from-layer="1299" from-port="3" to-layer="1306" to-port="0" />
		<edge from-layer="1300" from-port="0" to-layer="1301" to-port="1" />
		<edge from-layer="1301" from-port="2" to-layer="1305" to-port="0" />
		<edge from-layer="1302" from-port="0" to-layer="1305" to-port="1" />
		<edge from-layer="1303" from-port="0" to-layer="1305" to-port="2" />
		<edge from-layer="1304" from-port="0" to-layer="1305" to-port="3" />
		<edge from-layer="1305" from-port="4" to-layer="1306" to-port="1" />
		<edge from-layer="1306" from-port="2" to-layer="1308" to-port="1" />
		<edge from-layer="1307" from-port="0" to-layer="1308" to-port="2" />
		<edge from-layer="1308" from-port="3" to-layer="1309" to-port="2" />
		<edge from-layer="1309" from-port="3" to-layer="1311" to-port="0" />
		<edge from-layer="1310" from-port="0" to-layer="1311" to-port="1" />
		<edge from-layer="1311" from-port="2" to-layer="1312" to-port="0" />
		<edge from-layer="1312" from-port="1" to-layer="1313" to-port="1" />
		<edge from-layer="1313" from-port="2" to-layer="1315" to-port="0" />
		<edge from-layer="1313" from-port="2" to-layer="1337" to-port="0" />
		<edge from-layer="1313" from-port="2" to-layer="1331" to-port="0" />
		<edge from-layer="1313" from-port="2" to-layer="1325" to-port="0" />
		<edge from-layer="1314" from-port="0" to-layer="1315" to-port="1" />
		<edge from-layer="1315" from-port="2" to-layer="1316" to-port="0" />
		<edge from-layer="1316" from-port="1" to-layer="1321" to-port="0" />
		<edge from-layer="1317" from-port="0" to-layer="1321" to-port="1" />
		<edge from-layer="1318" from-port="0" to-layer="1321" to-port="2" />
		<edge from-layer="1319" from-port="0" to-layer="1321" to-port="3" />
		<edge from-layer="1320" from-port="0" to-layer="1321" to-port="4" />
		<edge from-layer="1321" from-port="5" to-layer="1322" to-port="1" />
		<edge from-layer="1322" from-port="2" to-layer="1344" to-port="0" />
		<edge from-layer="1323" from-port="0" to-layer="1343" to-port="0" />
		<edge from-layer="1324" from-port="0" to-layer="1343" to-port="1" />
		<edge from-layer="1325" from-port="1" to-layer="1328" to-port="0" />
		<edge from-layer="1326" from-port="0" to-layer="1328" to-port="1" />
		<edge from-layer="1327" from-port="0" to-layer="1328" to-port="2" />
		<edge from-layer="1328" from-port="3" to-layer="1330" to-port="0" />
		<edge from-layer="1329" from-port="0" to-layer="1330" to-port="1" />
		<edge from-layer="1330" from-port="2" to-layer="1343" to-port="2" />
		<edge from-layer="1331" from-port="1" to-layer="1334" to-port="0" />
		<edge from-layer="1332" from-port="0" to-layer="1334" to-port="1" />
		<edge from-layer="1333" from-port="0" to-layer="1334" to-port="2" />
		<edge from-layer="1334" from-port="3" to-layer="1336" to-port="0" />
		<edge from-layer="1335" from-port="0" to-layer="1336" to-port="1" />
		<edge from-layer="1336" from-port="2" to-layer="1343" to-port="3" />
		<edge from-layer="1337" from-port="1" to-layer="1340" to-port="0" />
		<edge from-layer="1338" from-port="0" to-layer="1340" to-port="1" />
		<edge from-layer="1339" from-port="0" to-layer="1340" to-port="2" />
		<edge from-layer="1340" from-port="3" to-layer="1342" to-port="0" />
		<edge from-layer="1341" from-port="0" to-layer="1342" to-port="1" />
		<edge from-layer="1342" from-port="2" to-layer="1343" to-port="4" />
		<edge from-layer="1343" from-port="5" to-layer="1344" to-port="1" />
		<edge from-layer="1344" from-port="2" to-layer="1345" to-port="1" />
		<edge from-layer="1345" from-port="3" to-layer="1346" to-port="0" />
	</edges>
	<rt_info>
		<info name="OpenVINO Runtime" value="2026.5.0-23836-f36b4c17f38-releases/2026/5" />
		<framework>
			<m2occ.config value="{&quot;backbone_depth&quot;: 18, &quot;backbone_style&quot;: &quot;torchvision&quot;, &quot;backbone_width&quot;: 64, &quot;camera_names&quot;: [&quot;CAM_FRONT&quot;, &quot;CAM_FRONT_RIGHT&quot;, &quot;CAM_FRONT_LEFT&quot;, &quot;CAM_BACK&quot;, &quot;CAM_BACK_LEFT&quot;, &quot;CAM_BACK_RIGHT&quot;], &quot;dcn_stages&quot;: [false, false, true, true], &quot;encoder_layers&quot;: [1, 2], &quot;fmm&quot;: {&quot;ema_lambda&quot;: 0.1, &quot;num_prototypes&quot;: 3, &quot;temperature&quot;: 0.1}, &quot;fmm_at&quot;: &quot;encoder&quot;, &quot;fmm_mode&quot;: &quot;single&quot;, &quot;fpn_channels&quot;: 64, &quot;fpn_strides&quot;: [8, 16], &quot;image_height&quot;: 160, &quot;image_width&quot;: 288, &quot;input_fit&quot;: &quot;resize&quot;, &quot;lifting_style&quot;: &quot;m2occ&quot;, &quot;mmr&quot;: {&quot;blocks&quot;: 3, &quot;dim&quot;: 96, &quot;heads&quot;: 4, &quot;layer_scale_init&quot;: 0.1, &quot;loss_weight&quot;: 1.0, &quot;mlp_ratio&quot;: 4.0, &quot;strip_skip&quot;: true}, &quot;name&quot;: &quot;small&quot;, &quot;num_heads&quot;: 4, &quot;num_points&quot;: [4, 4], &quot;out_dim&quot;: 24, &quot;pc_range&quot;: [-50.0, -50.0, -5.0, 50.0, 50.0, 3.0], &quot;use_fmm&quot;: true, &quot;use_mmr&quot;: true, &quot;volume_dims&quot;: [48, 96], &quot;volume_sizes&quot;: [[50, 50, 4], [25, 25, 2]]}" />
			<m2occ.stage value="mmr" />
		</framework>
		<nncf>
			<friendly_names_were_updated value="True" />
			<quantization>
				<advanced_parameters value="{}" />
				<fast_bias_correction value="True" />
				<ignored_scope>
					<types value="['Add', 'Broadcast', 'Concat', 'Constant', 'Convert', 'Divide', 'Equal', 'Erf', 'FloorMod', 'Gather', 'Greater', 'GreaterEqual', 'Less', 'LogicalAnd', 'MVN', 'Maximum', 'Minimum', 'Multiply', 'Parameter', 'Range', 'ReduceSum', 'Reshape', 'Result', 'Select', 'ShapeOf', 'Slice', 'Softmax', 'Sqrt', 'Squeeze', 'Subtract', 'Transpose', 'Unsqueeze']" />
				</ignored_scope>
				<model_type value="None" />
				<preset value="mixed" />
				<subset_size value="16" />
				<target_device value="ANY" />
			</quantization>
			<version value="3.4.0" />
		</nncf>
	</rt_info>
</net>
